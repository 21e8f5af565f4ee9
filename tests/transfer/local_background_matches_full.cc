// After a remesh most new quadrature points are those of kept cells; the
// solver names them as coinciding candidates, and transfer_states serves the
// few others from Delaunay triangulations of the old points around them
// instead of the triangulation of all old points. This test checks that
// the result is bitwise that of the triangulation of all old points:
//
// 1. On a perturbed 40 x 40 grid of old points carrying a nonlinear state,
//    all new points but a patch of moved interior points and a few points on
//    and beyond the hull get their old point as candidate. The transfer
//    with candidates must equal the one without, value for value, and only
//    the points on and beyond the hull may need the complete triangulation.
// 2. Candidates that do not coincide are not copied, and a candidate list
//    of the wrong length is an error.
// 3. A point on an edge shared by a sliver (below the radius ratio
//    threshold) and a well-shaped triangle is interpolated on that edge,
//    whichever of the two triangles the point location reports.

#include <surfin/transfer/state_transfer.h>

#include <algorithm>
#include <iostream>

#include "transfer_test_tools.h"

using namespace surfin::transfer;
using transfer_tests::yes_no;

QuadratureStates
nonlinear_states(const std::vector<dealii::Point<2>> &positions)
{
  QuadratureStates states;
  states.tensor_kinds = {TensorKind::deformation, TensorKind::plain};
  states.scalar_kinds = {ScalarKind::volume_ratio, ScalarKind::plain};
  states.positions    = positions;
  states.allocate();
  for (std::size_t q = 0; q < states.n_points(); ++q)
    {
      const double               x = positions[q][0], y = positions[q][1];
      const dealii::Tensor<2, 3> F =
        transfer_tests::rotation_z(0.3 * std::sin(3. * x + 2. * y)) *
        transfer_tests::diagonal(1. + 0.2 * x, 1. - 0.1 * y, 1. + 0.05 * x * y);
      states.tensors[2 * q]     = F;
      states.tensors[2 * q + 1] = std::exp(x) * dealii::transpose(F);
      states.scalars[2 * q]     = dealii::determinant(F);
      states.scalars[2 * q + 1] = std::exp(x) * std::cos(y);
    }
  return states;
}

QuadratureStates
transfer(const TransferParameters            &parameters,
         const QuadratureStates              &old,
         const std::vector<dealii::Point<2>> &positions,
         const std::vector<unsigned int>     &candidates,
         const std::string                   &name)
{
  QuadratureStates new_states = transfer_tests::states_at(old, positions);
  const TransferStatistics statistics =
    transfer_states(parameters, old, new_states, candidates);
  std::cout << name << ": coincident " << statistics.n_coincident
            << ", interpolated " << statistics.n_interpolated
            << ", closest point " << statistics.n_closest_point
            << "; from the complete triangulation "
            << statistics.n_from_complete_triangulation << std::endl;
  return new_states;
}

bool
bitwise_equal(const QuadratureStates &a, const QuadratureStates &b)
{
  return a.tensors == b.tensors && a.scalars == b.scalars;
}

int
main()
{
  try
    {
      // 1. Local triangulations against the complete one.
      const unsigned int n = 40;
      const double       h = 1. / n;
      const auto old = nonlinear_states(transfer_tests::perturbed_grid(n, 0.3));
      std::vector<dealii::Point<2>> positions = old.positions;
      std::vector<unsigned int>     candidates(positions.size());
      unsigned int                  n_moved = 0, n_on_hull = 0;
      for (unsigned int i = 0; i < positions.size(); ++i)
        {
          candidates[i]            = i;
          const dealii::Point<2> x = positions[i];
          if (x[0] > 0.4 && x[0] < 0.5 && x[1] > 0.4 && x[1] < 0.5)
            {
              positions[i] += dealii::Tensor<1, 2>({0.3 * h, 0.2 * h});
              candidates[i] = dealii::numbers::invalid_unsigned_int;
              ++n_moved;
            }
          // Half way along the left edge of the hull, between two old
          // points (both on x = 0).
          if (x[0] == 0. && x[1] > 0.3 && x[1] < 0.45)
            {
              positions[i][1] += 0.5 * h;
              candidates[i] = dealii::numbers::invalid_unsigned_int;
              ++n_on_hull;
            }
        }
      // Beyond the hull.
      positions.emplace_back(-0.1, 0.5);
      candidates.push_back(dealii::numbers::invalid_unsigned_int);
      std::cout << "old points " << old.n_points() << ", moved interior points "
                << n_moved << ", points on the hull " << n_on_hull
                << ", beyond it 1" << std::endl;

      for (const auto &[name, method, treatment] :
           {std::make_tuple("BTM-ISO2",
                            Method::background_triangle,
                            IsochoricTreatment::iso2),
            std::make_tuple("BTM-ISO0",
                            Method::background_triangle,
                            IsochoricTreatment::iso0),
            std::make_tuple("CPM",
                            Method::closest_point,
                            IsochoricTreatment::iso2)})
        {
          TransferParameters parameters;
          parameters.method              = method;
          parameters.isochoric_treatment = treatment;
          const auto with_candidates =
            transfer(parameters,
                     old,
                     positions,
                     candidates,
                     std::string(name) + " with candidates");
          const auto complete = transfer(
            parameters, old, positions, {}, std::string(name) + " without");
          std::cout << "  bitwise equal: "
                    << yes_no(bitwise_equal(with_candidates, complete))
                    << std::endl;
        }

      // 2. Candidates that do not coincide, and a wrong number of them.
      {
        TransferParameters parameters;
        parameters.method = Method::background_triangle;
        std::vector<unsigned int> shifted(positions.size());
        for (unsigned int i = 0; i < shifted.size(); ++i)
          shifted[i] = (i + 1) % old.n_points();
        const auto wrong = transfer(
          parameters, old, positions, shifted, "BTM-ISO2, wrong candidates");
        const auto complete =
          transfer(parameters, old, positions, {}, "BTM-ISO2 without");
        std::cout << "  bitwise equal: "
                  << yes_no(bitwise_equal(wrong, complete)) << std::endl;
        try
          {
            transfer(parameters,
                     old,
                     positions,
                     {0, 1},
                     "BTM-ISO2, two candidates for all points");
          }
        catch (const std::invalid_argument &error)
          {
            std::cout << "  error: " << error.what() << std::endl;
          }
      }

      // 3. A point on the edge (0,0)-(1,0) between the sliver
      //    (0,0), (1,0), (2,-0.01) and the triangle (0,0), (1,0), (0.5,1);
      //    both are Delaunay. Along the edge the linear interpolation is the
      //    mean of the two end points.
      {
        std::vector<dealii::Point<2>> corners = {{0., 0.},
                                                 {0.5, 1.},
                                                 {1., 0.},
                                                 {2., -0.01}};
        TransferParameters            parameters;
        parameters.method              = Method::background_triangle;
        parameters.isochoric_treatment = IsochoricTreatment::iso0;
        // In every order of the old points, as the point location may report
        // either triangle.
        bool mean_of_ends = true;
        do
          {
            QuadratureStates edge_old;
            edge_old.tensor_kinds = {TensorKind::plain};
            edge_old.scalar_kinds = {ScalarKind::plain};
            edge_old.positions    = corners;
            edge_old.allocate();
            for (unsigned int i = 0; i < 4; ++i)
              {
                edge_old.tensors[i] =
                  corners[i][0] * transfer_tests::diagonal(1, 2, 3);
                edge_old.scalars[i] = 10. * corners[i][0];
              }
            QuadratureStates on_edge =
              transfer_tests::states_at(edge_old, {{0.5, 0.}});
            const TransferStatistics statistics =
              transfer_states(parameters, edge_old, on_edge);
            mean_of_ends =
              mean_of_ends && statistics.n_interpolated == 1 &&
              on_edge.scalars[0] == 5. &&
              on_edge.tensors[0] == 0.5 * transfer_tests::diagonal(1, 2, 3);
          }
        while (std::next_permutation(
          corners.begin(), corners.end(), [](const auto &a, const auto &b) {
            return std::make_pair(a[0], a[1]) < std::make_pair(b[0], b[1]);
          }));
        std::cout << "point on the edge of a sliver and a good triangle, in "
                     "all 24 orders of the old points: interpolated to the "
                     "mean of the edge's ends: "
                  << yes_no(mean_of_ends) << std::endl;
      }
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
