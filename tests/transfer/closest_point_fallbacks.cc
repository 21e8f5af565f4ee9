// Where BTM cannot interpolate, it copies the data of the closest old point:
// outside the convex hull of the old points, inside background triangles
// with radius ratio below the threshold (2.58), and when the old points
// span no triangle at all (collinear, or fewer than three). CPM always
// copies from the closest old point.
//
// The old points
//
//   (0,0) ------------------------------ (2,0)
//        `---------- (1,-0.01) ---------'
//   (0,-1) ----------- (1,-1) ---------- (2,-1)
//
// have the boundary sliver (0,0), (1,-0.01), (2,0) in their Delaunay
// triangulation: its circumcircle (radius ~50) lies above the other points.

#include <surfin/remeshing/point_cloud.h>
#include <surfin/transfer/state_transfer.h>

#include <iostream>

#include "transfer_test_tools.h"

using namespace surfin::transfer;
using transfer_tests::yes_no;

QuadratureStates
old_states(const std::vector<dealii::Point<2>> &positions)
{
  QuadratureStates states;
  states.tensor_kinds = {TensorKind::deformation};
  states.scalar_kinds = {ScalarKind::plain};
  states.positions    = positions;
  states.allocate();
  for (std::size_t q = 0; q < states.n_points(); ++q)
    {
      states.tensors[q] = (1. + 0.1 * q) * transfer_tests::diagonal(1., 1., 1.);
      states.tensors[q][0][1] = 0.05 * q;
      states.scalars[q]       = q + 1.;
    }
  return states;
}

std::size_t
closest_old_point(const QuadratureStates &old, const dealii::Point<2> &x)
{
  std::size_t closest = 0;
  for (std::size_t i = 1; i < old.n_points(); ++i)
    if (x.distance(old.positions[i]) < x.distance(old.positions[closest]))
      closest = i;
  return closest;
}

bool
is_copy_of_closest(const QuadratureStates &old,
                   const QuadratureStates &new_states,
                   const std::size_t       q)
{
  const std::size_t i = closest_old_point(old, new_states.positions[q]);
  return new_states.tensors[q] == old.tensors[i] &&
         new_states.scalars[q] == old.scalars[i];
}

QuadratureStates
transfer(const TransferParameters            &parameters,
         const QuadratureStates              &old,
         const std::vector<dealii::Point<2>> &positions,
         const std::string                   &name)
{
  QuadratureStates new_states = transfer_tests::states_at(old, positions);
  const TransferStatistics statistics =
    transfer_states(parameters, old, new_states);
  std::cout << name << ": coincident " << statistics.n_coincident
            << ", interpolated " << statistics.n_interpolated
            << ", closest point " << statistics.n_closest_point << std::endl;
  return new_states;
}

int
main()
{
  try
    {
      const QuadratureStates old = old_states(
        {{0., 0.}, {2., 0.}, {1., -0.01}, {0., -1.}, {1., -1.}, {2., -1.}});

      // The premise: the sliver's r_in / r_circum (from the remeshing
      // module's own inradius and circumradius) lies below the default
      // threshold (2.58) of the transfer.
      const double sliver_ratio =
        surfin::remeshing::inradius({0., 0.}, {1., -0.01}, {2., 0.}) /
        surfin::remeshing::circumradius({0., 0.}, {1., -0.01}, {2., 0.});
      const double default_threshold =
        TransferParameters().radius_ratio_threshold;
      std::cout << "sliver r_in / r_circum = " << sliver_ratio
                << ", below the default threshold " << default_threshold << ": "
                << yes_no(sliver_ratio < default_threshold) << std::endl;

      // In the sliver (closest: (0,0)), outside the hull on two sides, and
      // inside a well-shaped triangle.
      const std::vector<dealii::Point<2>> positions = {{0.3, -0.001},
                                                       {3., 0.5},
                                                       {-0.5, -1.5},
                                                       {0.9, -0.5}};

      TransferParameters parameters;
      parameters.method              = Method::background_triangle;
      parameters.isochoric_treatment = IsochoricTreatment::iso2;
      const QuadratureStates btm =
        transfer(parameters, old, positions, "BTM-ISO2");
      std::cout << "  point in sliver copies its closest point: "
                << yes_no(is_copy_of_closest(old, btm, 0)) << std::endl
                << "  points outside the hull copy their closest points: "
                << yes_no(is_copy_of_closest(old, btm, 1) &&
                          is_copy_of_closest(old, btm, 2))
                << std::endl
                << "  point in a good triangle is no copy: "
                << yes_no(!is_copy_of_closest(old, btm, 3)) << std::endl;

      parameters.radius_ratio_threshold = 0.;
      const QuadratureStates btm_no_threshold =
        transfer(parameters, old, positions, "BTM-ISO2, threshold 0");
      std::cout << "  point in sliver is interpolated, no copy: "
                << yes_no(!is_copy_of_closest(old, btm_no_threshold, 0))
                << std::endl;

      parameters.method          = Method::closest_point;
      const QuadratureStates cpm = transfer(parameters, old, positions, "CPM");
      bool                   all_closest = true;
      for (std::size_t q = 0; q < positions.size(); ++q)
        all_closest = all_closest && is_copy_of_closest(old, cpm, q);
      std::cout << "  all points copy their closest points: "
                << yes_no(all_closest) << std::endl;

      // Old points that span no triangle.
      parameters.method                          = Method::background_triangle;
      const std::vector<dealii::Point<2>> probes = {{0.4, 0.1},
                                                    {1.6, -0.2},
                                                    {5., 5.}};
      for (const auto &[name, points] :
           {std::make_pair(
              "collinear old points",
              std::vector<dealii::Point<2>>{{0., 0.}, {1., 0.}, {2., 0.}}),
            std::make_pair("two old points",
                           std::vector<dealii::Point<2>>{{0., 0.}, {2., 0.}}),
            std::make_pair("one old point",
                           std::vector<dealii::Point<2>>{{1., 0.}})})
        {
          const QuadratureStates degenerate_old = old_states(points);
          const QuadratureStates result =
            transfer(parameters,
                     degenerate_old,
                     probes,
                     std::string("BTM-ISO2, ") + name);
          bool copies = true;
          for (std::size_t q = 0; q < probes.size(); ++q)
            copies = copies && is_copy_of_closest(degenerate_old, result, q);
          std::cout << "  all points copy their closest points: "
                    << yes_no(copies) << std::endl;
        }
    }
  catch (const std::exception &exc)
    {
      std::cerr << "Exception: " << exc.what() << std::endl;
      return 1;
    }
  return 0;
}
