#include <deal.II/base/bounding_box.h>
#include <deal.II/base/symmetric_tensor.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <surfin/transfer/state_transfer.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace surfin
{
  namespace transfer
  {
    namespace
    {
      using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
      using VertexBase =
        CGAL::Triangulation_vertex_base_with_info_2<unsigned int, Kernel>;
      using DataStructure = CGAL::Triangulation_data_structure_2<
        VertexBase,
        CGAL::Triangulation_face_base_2<Kernel>>;
      using BackgroundTriangulation =
        CGAL::Delaunay_triangulation_2<Kernel, DataStructure>;
      using CGALPoint = Kernel::Point_2;


      /// The linear interpolation (2.56) of three values.
      template <typename Value>
      Value
      linear_interpolation(const std::array<Value, 3>  &values,
                           const std::array<double, 3> &weights)
      {
        return weights[0] * values[0] + weights[1] * values[1] +
               weights[2] * values[2];
      }


      /// The logarithms of the polar decomposition F = R U that ISO2
      /// interpolates: the rotation vector omega with R = exp([omega]_x) and
      /// log U.
      struct PolarLogarithm
      {
        dealii::Tensor<1, 3>          rotation_vector;
        dealii::SymmetricTensor<2, 3> log_stretch;
      };


      /// The skew tensor [omega]_x with [omega]_x v = omega x v.
      dealii::Tensor<2, 3>
      skew_tensor(const dealii::Tensor<1, 3> &omega)
      {
        dealii::Tensor<2, 3> W;
        W[0][1] = -omega[2];
        W[0][2] = omega[1];
        W[1][0] = omega[2];
        W[1][2] = -omega[0];
        W[2][0] = -omega[1];
        W[2][1] = omega[0];
        return W;
      }


      /**
       * The rotation vector theta n, theta in [0, pi], of a rotation R. The
       * angle comes from atan2(sin, cos), which, unlike acos((tr R - 1)/2),
       * is accurate near 0 and pi and needs no clamping. For theta <= pi/2,
       * log R = theta/(2 sin theta) (R - R^T) is computed from the axial
       * vector sin(theta) n of the skew part; theta / sin(theta) computed so
       * stays accurate as theta -> 0, only R = I needs a guard. Beyond pi/2
       * the skew part vanishes as theta -> pi and loses the axis to
       * round-off, so the axis is taken from the symmetric part cos(theta) I
       * + (1 - cos(theta)) n x n instead, and only its sign from the skew
       * part. At theta = pi both signs describe the same rotation.
       */
      dealii::Tensor<1, 3>
      rotation_logarithm(const dealii::Tensor<2, 3> &R)
      {
        const dealii::Tensor<1, 3> sin_axis({0.5 * (R[2][1] - R[1][2]),
                                             0.5 * (R[0][2] - R[2][0]),
                                             0.5 * (R[1][0] - R[0][1])});
        const double               sin_theta = sin_axis.norm();
        const double               cos_theta = 0.5 * (dealii::trace(R) - 1.);
        const double               theta     = std::atan2(sin_theta, cos_theta);

        if (cos_theta >= 0)
          return (sin_theta > 0 ? theta / sin_theta : 1.) * sin_axis;

        dealii::Tensor<2, 3> axis_dyad = 0.5 * (R + dealii::transpose(R));
        for (unsigned int i = 0; i < 3; ++i)
          axis_dyad[i][i] -= cos_theta;
        // The row with the largest diagonal entry is the best conditioned
        // multiple of n.
        unsigned int k = 0;
        for (unsigned int i = 1; i < 3; ++i)
          if (axis_dyad[i][i] > axis_dyad[k][k])
            k = i;
        dealii::Tensor<1, 3> axis = axis_dyad[k] / axis_dyad[k].norm();
        if (axis * sin_axis < 0)
          axis = -axis;
        return theta * axis;
      }


      /// Rodrigues' formula R = I + sin(theta)/theta W + (1 - cos(theta)) /
      /// theta^2 W^2 for W = [omega]_x, theta = |omega|; the second factor is
      /// written with sin(theta/2) to avoid the cancellation in 1 - cos.
      dealii::Tensor<2, 3>
      rotation_exponential(const dealii::Tensor<1, 3> &omega)
      {
        const double theta      = omega.norm();
        const double half_theta = 0.5 * theta;
        const double sinc       = theta > 0 ? std::sin(theta) / theta : 1.;
        const double sinc_half =
          half_theta > 0 ? std::sin(half_theta) / half_theta : 1.;

        const dealii::Tensor<2, 3> W = skew_tensor(omega);
        return dealii::unit_symmetric_tensor<3>() + sinc * W +
               (0.5 * sinc_half * sinc_half) * (W * W);
      }


      using EigenSystem =
        std::array<std::pair<double, dealii::Tensor<1, 3>>, 3>;

      /// sum_i f(lambda_i) n_i x n_i of the eigen system (lambda_i, n_i) of a
      /// symmetric tensor.
      template <typename ScalarFunction>
      dealii::SymmetricTensor<2, 3>
      spectral_function(const EigenSystem    &eigen_system,
                        const ScalarFunction &f)
      {
        dealii::SymmetricTensor<2, 3> result;
        for (const auto &[eigenvalue, eigenvector] : eigen_system)
          {
            const double f_value = f(eigenvalue);
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = i; j < 3; ++j)
                result[i][j] += f_value * eigenvector[i] * eigenvector[j];
          }
        return result;
      }


      void
      check_positive_volume_ratio(const double J)
      {
        if (!(J > 0))
          throw std::domain_error(
            "ISO1/ISO2 need positive volume ratios, got J = " +
            std::to_string(J));
      }


      /// F = R U with U = sqrt(C), C = F^T F, from one eigen decomposition
      /// of C; R = F U^{-1}.
      PolarLogarithm
      polar_logarithm(const dealii::Tensor<2, 3> &F)
      {
        check_positive_volume_ratio(dealii::determinant(F));

        const EigenSystem C_eigen_system =
          dealii::eigenvectors(dealii::symmetrize(dealii::transpose(F) * F));
        const dealii::SymmetricTensor<2, 3> inverse_stretch =
          spectral_function(C_eigen_system, [](const double lambda_squared) {
            return 1. / std::sqrt(lambda_squared);
          });

        PolarLogarithm log;
        log.log_stretch =
          spectral_function(C_eigen_system, [](const double lambda_squared) {
            return 0.5 * std::log(lambda_squared);
          });
        log.rotation_vector = rotation_logarithm(
          F * static_cast<dealii::Tensor<2, 3>>(inverse_stretch));
        return log;
      }


      /**
       * ISO2: interpolate log R and log U. A rotation vector omega = theta n
       * and (theta - 2 pi) n describe the same rotation; near theta = pi
       * neighbouring rotations can have rotation vectors of opposite sign.
       * So every rotation vector is first moved to the representative closest
       * to the one with the largest weight, which makes, e.g., the mean of
       * rotations by +179 and -179 degrees about z the rotation by 180
       * degrees, not the identity.
       */
      dealii::Tensor<2, 3>
      interpolate_polar_logarithms(const std::array<dealii::Tensor<2, 3>, 3> &F,
                                   const std::array<double, 3> &weights)
      {
        std::array<PolarLogarithm, 3> logs;
        for (unsigned int i = 0; i < 3; ++i)
          logs[i] = polar_logarithm(F[i]);

        const unsigned int reference =
          std::max_element(weights.begin(), weights.end()) - weights.begin();
        const dealii::Tensor<1, 3> &omega_reference =
          logs[reference].rotation_vector;

        dealii::Tensor<1, 3>          rotation_vector;
        dealii::SymmetricTensor<2, 3> log_stretch;
        for (unsigned int i = 0; i < 3; ++i)
          {
            dealii::Tensor<1, 3> omega = logs[i].rotation_vector;
            const double         theta = omega.norm();
            if (theta > 0)
              {
                const dealii::Tensor<1, 3> shifted =
                  (1. - 2. * dealii::numbers::PI / theta) * omega;
                if ((shifted - omega_reference).norm_square() <
                    (omega - omega_reference).norm_square())
                  omega = shifted;
              }
            rotation_vector += weights[i] * omega;
            log_stretch += weights[i] * logs[i].log_stretch;
          }

        return rotation_exponential(rotation_vector) *
               static_cast<dealii::Tensor<2, 3>>(
                 spectral_function(dealii::eigenvectors(log_stretch),
                                   [](const double x) { return std::exp(x); }));
      }


      /// r_in / r_circum = 2 (2A)^2 / (a b c (a + b + c)) of the triangle
      /// (p0, p1, p2) with side lengths a, b, c and area A.
      double
      radius_ratio(const CGALPoint &p0,
                   const CGALPoint &p1,
                   const CGALPoint &p2)
      {
        const double a          = std::sqrt(CGAL::squared_distance(p1, p2));
        const double b          = std::sqrt(CGAL::squared_distance(p2, p0));
        const double c          = std::sqrt(CGAL::squared_distance(p0, p1));
        const double twice_area = (p1.x() - p0.x()) * (p2.y() - p0.y()) -
                                  (p2.x() - p0.x()) * (p1.y() - p0.y());
        return 2. * twice_area * twice_area / (a * b * c * (a + b + c));
      }


      /// The linear shape functions N^A of the triangle (p0, p1, p2) at p,
      /// i.e. its barycentric coordinates: (2.57) solved for xi.
      std::array<double, 3>
      barycentric_coordinates(const CGALPoint &p0,
                              const CGALPoint &p1,
                              const CGALPoint &p2,
                              const CGALPoint &p)
      {
        const double x1 = p1.x() - p0.x(), y1 = p1.y() - p0.y();
        const double x2 = p2.x() - p0.x(), y2 = p2.y() - p0.y();
        const double x = p.x() - p0.x(), y = p.y() - p0.y();
        const double twice_area = x1 * y2 - x2 * y1;
        const double xi_1       = (x * y2 - x2 * y) / twice_area;
        const double xi_2       = (x1 * y - x * y1) / twice_area;
        return {{1. - xi_1 - xi_2, xi_1, xi_2}};
      }


      /// Copy all state variables of old point @p old_point to new point
      /// @p new_point (bitwise).
      void
      copy_point(const QuadratureStates &old_states,
                 const std::size_t       old_point,
                 QuadratureStates       &new_states,
                 const std::size_t       new_point)
      {
        const unsigned int n_tensors = old_states.n_tensors();
        const unsigned int n_scalars = old_states.n_scalars();
        std::copy_n(old_states.tensors.begin() + old_point * n_tensors,
                    n_tensors,
                    new_states.tensors.begin() + new_point * n_tensors);
        std::copy_n(old_states.scalars.begin() + old_point * n_scalars,
                    n_scalars,
                    new_states.scalars.begin() + new_point * n_scalars);
      }


      /// (2.56) for all state variables of new point @p new_point from the
      /// old points @p corners.
      void
      interpolate_point(const QuadratureStates           &old_states,
                        const std::array<std::size_t, 3> &corners,
                        const std::array<double, 3>      &weights,
                        const IsochoricTreatment          treatment,
                        QuadratureStates                 &new_states,
                        const std::size_t                 new_point)
      {
        const unsigned int n_tensors = old_states.n_tensors();
        for (unsigned int k = 0; k < n_tensors; ++k)
          {
            std::array<dealii::Tensor<2, 3>, 3> values;
            for (unsigned int i = 0; i < 3; ++i)
              values[i] = old_states.tensors[corners[i] * n_tensors + k];
            switch (old_states.tensor_kinds[k])
              {
                case TensorKind::deformation:
                  new_states.tensors[new_point * n_tensors + k] =
                    interpolate_deformation(values, weights, treatment);
                  break;
                case TensorKind::isochoric_deformation:
                  new_states.tensors[new_point * n_tensors + k] =
                    interpolate_deformation(values,
                                            weights,
                                            IsochoricTreatment::iso2);
                  break;
                default:
                  new_states.tensors[new_point * n_tensors + k] =
                    linear_interpolation(values, weights);
              }
          }

        const unsigned int n_scalars = old_states.n_scalars();
        for (unsigned int k = 0; k < n_scalars; ++k)
          {
            std::array<double, 3> values;
            for (unsigned int i = 0; i < 3; ++i)
              values[i] = old_states.scalars[corners[i] * n_scalars + k];
            new_states.scalars[new_point * n_scalars + k] =
              old_states.scalar_kinds[k] == ScalarKind::volume_ratio
                ? interpolate_volume_ratio(values, weights, treatment)
                : linear_interpolation(values, weights);
          }
      }
    } // namespace


    void
    QuadratureStates::allocate()
    {
      tensors.assign(n_points() * n_tensors(), dealii::Tensor<2, 3>());
      scalars.assign(n_points() * n_scalars(), 0.);
    }


    void
    TransferParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "method",
        "CPM",
        dealii::Patterns::Selection("CPM|BTM-ISO0|BTM-ISO1|BTM-ISO2"),
        "Transfer of the state variables to the new quadrature points "
        "(section 2.4.2). CPM: copy from the closest old quadrature point. "
        "BTM: interpolate in the background Delaunay triangulation of the old "
        "quadrature points, copying where points coincide; deformation "
        "gradients are interpolated component-wise (ISO0), with J^{1/3} and "
        "J^{-1/3} F separately (ISO1), or via log R and log U of F = R U "
        "(ISO2, preserves det F of isochoric states exactly).");
      prm.declare_entry(
        "radius ratio threshold",
        "0.005",
        dealii::Patterns::Double(0., 1.),
        "BTM does not interpolate in background triangles whose ratio of "
        "inscribed to circumscribed radius is below this value (2.58), but "
        "copies from the closest old quadrature point. An equilateral "
        "triangle has 0.5.");
      prm.declare_entry(
        "coincidence tolerance",
        "1e-10",
        dealii::Patterns::Double(0.),
        "A new quadrature point closer to an old one than this times the "
        "diameter of the bounding box of the old quadrature points coincides "
        "with it and receives a bitwise copy of its data.");
    }


    void
    TransferParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string name = prm.get("method");
      if (name == "CPM")
        {
          method = Method::closest_point;
          // Irrelevant for CPM; the default keeps parsing a function of the
          // input alone.
          isochoric_treatment = IsochoricTreatment::iso2;
        }
      else
        {
          method = Method::background_triangle;
          if (name == "BTM-ISO0")
            isochoric_treatment = IsochoricTreatment::iso0;
          else if (name == "BTM-ISO1")
            isochoric_treatment = IsochoricTreatment::iso1;
          else
            isochoric_treatment = IsochoricTreatment::iso2;
        }
      radius_ratio_threshold = prm.get_double("radius ratio threshold");
      coincidence_tolerance  = prm.get_double("coincidence tolerance");
    }


    dealii::Tensor<2, 3>
    interpolate_deformation(const std::array<dealii::Tensor<2, 3>, 3> &F,
                            const std::array<double, 3>               &weights,
                            const IsochoricTreatment treatment)
    {
      switch (treatment)
        {
          case IsochoricTreatment::iso0:
            return linear_interpolation(F, weights);

          case IsochoricTreatment::iso1:
            {
              double               volumetric = 0.;
              dealii::Tensor<2, 3> isochoric;
              for (unsigned int i = 0; i < 3; ++i)
                {
                  const double J = dealii::determinant(F[i]);
                  check_positive_volume_ratio(J);
                  const double cbrt_J = std::cbrt(J);
                  volumetric += weights[i] * cbrt_J;
                  isochoric += (weights[i] / cbrt_J) * F[i];
                }
              return volumetric * isochoric;
            }

          case IsochoricTreatment::iso2:
            return interpolate_polar_logarithms(F, weights);
        }
      throw std::invalid_argument("interpolate_deformation: unknown treatment");
    }


    double
    interpolate_volume_ratio(const std::array<double, 3> &J,
                             const std::array<double, 3> &weights,
                             const IsochoricTreatment     treatment)
    {
      switch (treatment)
        {
          case IsochoricTreatment::iso0:
            return linear_interpolation(J, weights);

          case IsochoricTreatment::iso1:
            {
              double cbrt_J = 0.;
              for (unsigned int i = 0; i < 3; ++i)
                {
                  check_positive_volume_ratio(J[i]);
                  cbrt_J += weights[i] * std::cbrt(J[i]);
                }
              return cbrt_J * cbrt_J * cbrt_J;
            }

          case IsochoricTreatment::iso2:
            {
              double log_J = 0.;
              for (unsigned int i = 0; i < 3; ++i)
                {
                  check_positive_volume_ratio(J[i]);
                  log_J += weights[i] * std::log(J[i]);
                }
              return std::exp(log_J);
            }
        }
      throw std::invalid_argument(
        "interpolate_volume_ratio: unknown treatment");
    }


    TransferStatistics
    transfer_states(const TransferParameters &parameters,
                    const QuadratureStates   &old_states,
                    QuadratureStates         &new_states)
    {
      if (new_states.tensor_kinds != old_states.tensor_kinds ||
          new_states.scalar_kinds != old_states.scalar_kinds)
        throw std::invalid_argument(
          "transfer_states: old and new states have different kinds");
      if (old_states.n_points() == 0)
        throw std::invalid_argument(
          "transfer_states: there are no old quadrature points");
      if (old_states.tensors.size() !=
            old_states.n_points() * old_states.n_tensors() ||
          old_states.scalars.size() !=
            old_states.n_points() * old_states.n_scalars())
        throw std::invalid_argument(
          "transfer_states: the old data do not match the old positions and "
          "kinds");

      new_states.allocate();

      const auto bounding_box =
        dealii::BoundingBox<2>(old_states.positions).get_boundary_points();
      const double diameter = bounding_box.first.distance(bounding_box.second);
      const double coincidence_distance =
        parameters.coincidence_tolerance * diameter;
      const double squared_coincidence_distance =
        coincidence_distance * coincidence_distance;

      // Coinciding points first, by a hash grid with cells of the
      // coincidence distance: after a remesh most new quadrature points sit
      // on old ones, and CGAL's queries on such points fall back to exact
      // arithmetic. Any old point within the distance lies in the 3x3 cells
      // around the new point, so the closest of them is the closest old
      // point overall.
      const double cell_size = std::max(coincidence_distance, 1e-14 * diameter);
      using CellKey          = std::pair<long long, long long>;
      struct CellHash
      {
        std::size_t
        operator()(const CellKey &key) const
        {
          return std::hash<long long>()(key.first * 73856093LL) ^
                 std::hash<long long>()(key.second * 19349663LL);
        }
      };
      auto cell_of = [&](const dealii::Point<2> &x) {
        return CellKey(static_cast<long long>(std::floor(x[0] / cell_size)),
                       static_cast<long long>(std::floor(x[1] / cell_size)));
      };
      std::unordered_map<CellKey, std::vector<unsigned int>, CellHash> grid;
      grid.reserve(old_states.n_points());
      for (std::size_t i = 0; i < old_states.n_points(); ++i)
        grid[cell_of(old_states.positions[i])].push_back(i);
      auto coinciding_point = [&](const dealii::Point<2> &x) {
        const CellKey center  = cell_of(x);
        unsigned int  closest = dealii::numbers::invalid_unsigned_int;
        double        best    = squared_coincidence_distance;
        for (long long dx = -1; dx <= 1; ++dx)
          for (long long dy = -1; dy <= 1; ++dy)
            {
              const auto it =
                grid.find(CellKey(center.first + dx, center.second + dy));
              if (it == grid.end())
                continue;
              for (const unsigned int i : it->second)
                {
                  const double d2 = old_states.positions[i].distance_square(x);
                  if (d2 <= best &&
                      (closest == dealii::numbers::invalid_unsigned_int ||
                       d2 < best || i < closest))
                    {
                      best    = d2;
                      closest = i;
                    }
                }
            }
        return closest;
      };

      // The background triangulation serves the nearest-neighbour search of
      // both methods, and the point location of BTM; it is built only when
      // a new point does not coincide with an old one. The range insert sorts
      // the points spatially, which makes the construction fast.
      std::unique_ptr<BackgroundTriangulation> background;
      auto                                     build_background = [&]() {
        std::vector<std::pair<CGALPoint, unsigned int>> indexed_points;
        indexed_points.reserve(old_states.n_points());
        for (std::size_t i = 0; i < old_states.n_points(); ++i)
          indexed_points.emplace_back(CGALPoint(old_states.positions[i][0],
                                                old_states.positions[i][1]),
                                      static_cast<unsigned int>(i));
        background =
          std::make_unique<BackgroundTriangulation>(indexed_points.begin(),
                                                    indexed_points.end());
      };

      TransferStatistics statistics;
      // New points come element by element, so the face found for one point
      // is a good start for the walk to the next one.
      BackgroundTriangulation::Face_handle face;
      for (std::size_t q = 0; q < new_states.n_points(); ++q)
        {
          const unsigned int coinciding =
            coinciding_point(new_states.positions[q]);
          if (coinciding != dealii::numbers::invalid_unsigned_int)
            {
              copy_point(old_states, coinciding, new_states, q);
              ++statistics.n_coincident;
              continue;
            }

          if (!background)
            build_background();
          // With fewer than three old points, or all on one line, there is
          // no background triangle: then every point is served by its closest
          // old point (CGAL's nearest-vertex search is linear in this case).
          const bool has_triangles = background->dimension() == 2;
          const bool interpolate =
            parameters.method == Method::background_triangle && has_triangles;

          const CGALPoint                        p(new_states.positions[q][0],
                            new_states.positions[q][1]);
          BackgroundTriangulation::Locate_type   location;
          int                                    edge_index = 0;
          BackgroundTriangulation::Vertex_handle nearest;
          if (has_triangles)
            {
              face    = background->locate(p, location, edge_index, face);
              nearest = background->nearest_vertex(p, face);
            }
          else
            nearest = background->nearest_vertex(p);

          if (interpolate)
            {
              // A point on a hull edge may be reported in the infinite face
              // beside it; the finite one contains it as well.
              BackgroundTriangulation::Face_handle triangle = face;
              if (location == BackgroundTriangulation::EDGE &&
                  background->is_infinite(triangle))
                triangle = triangle->neighbor(edge_index);

              if (!background->is_infinite(triangle))
                {
                  const CGALPoint &p0 = triangle->vertex(0)->point();
                  const CGALPoint &p1 = triangle->vertex(1)->point();
                  const CGALPoint &p2 = triangle->vertex(2)->point();
                  if (radius_ratio(p0, p1, p2) >=
                      parameters.radius_ratio_threshold)
                    {
                      interpolate_point(old_states,
                                        {{triangle->vertex(0)->info(),
                                          triangle->vertex(1)->info(),
                                          triangle->vertex(2)->info()}},
                                        barycentric_coordinates(p0, p1, p2, p),
                                        parameters.isochoric_treatment,
                                        new_states,
                                        q);
                      ++statistics.n_interpolated;
                      continue;
                    }
                }
            }

          copy_point(old_states, nearest->info(), new_states, q);
          ++statistics.n_closest_point;
        }

      return statistics;
    }
  } // namespace transfer
} // namespace surfin
