#include <deal.II/base/bounding_box.h>
#include <deal.II/base/symmetric_tensor.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <surfin/base/key_groups.h>
#include <surfin/transfer/state_transfer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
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
      /// The Delaunay triangulation of the old points @p indices, each
      /// vertex knowing its index. The range insert sorts the points
      /// spatially, which makes the construction fast.
      BackgroundTriangulation
      make_background(const std::vector<dealii::Point<2>> &positions,
                      const std::vector<unsigned int>     &indices)
      {
        std::vector<std::pair<CGALPoint, unsigned int>> indexed_points;
        indexed_points.reserve(indices.size());
        for (const unsigned int i : indices)
          indexed_points.emplace_back(CGALPoint(positions[i][0],
                                                positions[i][1]),
                                      i);
        return BackgroundTriangulation(indexed_points.begin(),
                                       indexed_points.end());
      }


      /// Points sorted into the cells of a uniform grid over their bounding
      /// box, about one point per cell.
      class PointGrid
      {
      public:
        PointGrid(const std::vector<dealii::Point<2>> &positions,
                  const std::pair<dealii::Point<2>, dealii::Point<2>> &box)
            : origin(box.first)
        {
          const dealii::Tensor<1, 2> extent = box.second - box.first;
          const double               n      = positions.size();
          // A degenerate box (points on a line) has no area to share out.
          size = std::max({std::sqrt(extent[0] * extent[1] / n),
                           extent.norm() / n,
                           std::numeric_limits<double>::min()});
          for (unsigned int d = 0; d < 2; ++d)
            n_cells[d] = static_cast<unsigned int>(extent[d] / size) + 1;

          points_by_cell =
            base::group_by_key(n_cells[0] * n_cells[1], [&](auto emit) {
              for (unsigned int i = 0; i < positions.size(); ++i)
                emit(cell_of(positions[i]), i);
            });
        }

        double
        cell_size() const
        {
          return size;
        }

        /// The points in the cells at most @p rings cells away from the cell
        /// of one of the points @p queries of @p query_positions. They
        /// include all points closer to a query point than rings *
        /// cell_size().
        std::vector<unsigned int>
        points_near(const std::vector<dealii::Point<2>> &query_positions,
                    const std::vector<std::size_t>      &queries,
                    const unsigned int                   rings) const
        {
          std::vector<bool> selected(n_cells[0] * n_cells[1], false);
          for (const std::size_t q : queries)
            {
              const auto center = cell_coordinates(query_positions[q]);
              for (int i = center[0] - int(rings); i <= center[0] + int(rings);
                   ++i)
                for (int j = center[1] - int(rings);
                     j <= center[1] + int(rings);
                     ++j)
                  if (i >= 0 && j >= 0 && i < int(n_cells[0]) &&
                      j < int(n_cells[1]))
                    selected[j * n_cells[0] + i] = true;
            }
          std::vector<unsigned int> points;
          for (unsigned int c = 0; c < selected.size(); ++c)
            if (selected[c])
              points.insert(points.end(),
                            points_by_cell.items.begin() +
                              points_by_cell.start[c],
                            points_by_cell.items.begin() +
                              points_by_cell.start[c + 1]);
          return points;
        }

      private:
        /// The cell of @p x, clamped to the grid (query points may lie
        /// outside the box).
        std::array<int, 2>
        cell_coordinates(const dealii::Point<2> &x) const
        {
          std::array<int, 2> ij;
          for (unsigned int d = 0; d < 2; ++d)
            ij[d] = static_cast<int>(std::clamp(
              std::floor((x[d] - origin[d]) / size), 0., n_cells[d] - 1.));
          return ij;
        }

        unsigned int
        cell_of(const dealii::Point<2> &x) const
        {
          const auto ij = cell_coordinates(x);
          return ij[1] * n_cells[0] + ij[0];
        }

        dealii::Point<2>            origin;
        double                      size;
        std::array<unsigned int, 2> n_cells;
        /// The points in each grid cell.
        base::KeyGroups points_by_cell;
      };


      /**
       * A finite background triangle, its vertices rotated to start at the
       * lowest old point index: the same triangle then interpolates bitwise
       * alike in every triangulation that holds it.
       */
      struct Triangle
      {
        explicit Triangle(const BackgroundTriangulation::Face_handle &face)
        {
          unsigned int first = 0;
          for (unsigned int v = 1; v < 3; ++v)
            if (face->vertex(v)->info() < face->vertex(first)->info())
              first = v;
          for (unsigned int v = 0; v < 3; ++v)
            {
              const auto vertex = face->vertex((first + v) % 3);
              indices[v]        = vertex->info();
              points[v]         = vertex->point();
            }
          radius_ratio =
            surfin::transfer::radius_ratio(points[0], points[1], points[2]);
        }

        /// Whether the circumcircle lies in the disk of radius @p radius
        /// around @p p (a point of the triangle): then an old point inside
        /// the circle lies closer to p than @p radius.
        bool
        circumcircle_within(const CGALPoint &p, const double radius) const
        {
          const CGALPoint center =
            CGAL::circumcenter(points[0], points[1], points[2]);
          return std::sqrt(CGAL::squared_distance(center, p)) +
                   std::sqrt(CGAL::squared_distance(center, points[0])) <
                 radius;
        }

        /// Better shaped; of equal shape, the one with the lower indices, so
        /// that the choice does not depend on the order of the candidates.
        bool
        is_better_than(const Triangle &other) const
        {
          return radius_ratio > other.radius_ratio ||
                 (radius_ratio == other.radius_ratio &&
                  indices < other.indices);
        }

        std::array<std::size_t, 3> indices;
        std::array<CGALPoint, 3>   points;
        double                     radius_ratio;
      };


      /// What PointServer::serve() did with a point.
      enum class Outcome
      {
        served,
        needs_wider_neighbourhood,
        needs_complete_triangulation
      };


      /// Serves new points from old ones: bitwise copies of coinciding
      /// points, interpolation (2.56) in background triangles, copies of the
      /// closest old point; counts how each point was served.
      class PointServer
      {
      public:
        PointServer(const TransferParameters &parameters,
                    const QuadratureStates   &old_states,
                    const double              coincidence_distance,
                    QuadratureStates         &new_states)
            : parameters(parameters)
            , old_states(old_states)
            , coincidence_distance(coincidence_distance)
            , new_states(new_states)
        {
        }

        /// Copy old point @p candidate to new point @p q if they coincide.
        bool
        copy_if_coincident(const unsigned int candidate, const std::size_t q)
        {
          if (candidate >= old_states.n_points() || !coincides(candidate, q))
            return false;
          copy_point(old_states, candidate, new_states, q);
          ++statistics.n_coincident;
          return true;
        }

        /**
         * Serve new point @p q from a Delaunay triangulation of old points
         * that contains all old points closer to it than @p covered_radius
         * (infinity: all old points). Serves nothing where the answer might
         * differ in the triangulation of all old points: where the closest
         * vertex or the circumcircle of the containing triangle reaches
         * beyond the covered radius (a wider neighbourhood may settle it),
         * or where the point lies on or beyond the hull of a partial
         * triangulation (only the complete one settles that). @p face is
         * where the point location starts and what it found.
         */
        Outcome
        serve(const BackgroundTriangulation        &background,
              const double                          covered_radius,
              BackgroundTriangulation::Face_handle &face,
              const std::size_t                     q)
        {
          const bool      complete = std::isinf(covered_radius);
          const CGALPoint p(new_states.positions[q][0],
                            new_states.positions[q][1]);

          // With fewer than three old points, or all on one line, there is no
          // background triangle: then every point is served by its closest
          // old point (CGAL's nearest-vertex search is linear in this case).
          if (background.dimension() < 2)
            {
              if (!complete)
                return Outcome::needs_complete_triangulation;
              copy_closest(lowest_closest_index(background,
                                                p,
                                                background.nearest_vertex(p)),
                           q);
              return Outcome::served;
            }

          BackgroundTriangulation::Locate_type location;
          int                                  edge_index = 0;
          face               = background.locate(p, location, edge_index, face);
          const auto nearest = background.nearest_vertex(p, face);
          if (std::sqrt(CGAL::squared_distance(nearest->point(), p)) >
              covered_radius)
            return Outcome::needs_wider_neighbourhood;

          if (parameters.method == Method::background_triangle &&
              !coincides(nearest->info(), q))
            {
              // The triangles that contain p: two if it lies on an edge,
              // none outside the hull. On an edge both interpolate alike,
              // so the better shaped one serves.
              std::array<BackgroundTriangulation::Face_handle, 2> containing{
                {face, face}};
              if (location == BackgroundTriangulation::EDGE)
                containing[1] = face->neighbor(edge_index);
              std::optional<Triangle> best;
              for (const auto &f : containing)
                {
                  if (background.is_infinite(f))
                    {
                      // Beyond a hull edge of a partial triangulation may
                      // lie old points it does not hold.
                      if (!complete)
                        return Outcome::needs_complete_triangulation;
                      continue;
                    }
                  const Triangle triangle(f);
                  if (!complete &&
                      !triangle.circumcircle_within(p, covered_radius))
                    return Outcome::needs_wider_neighbourhood;
                  if (!best || triangle.is_better_than(*best))
                    best = triangle;
                }

              if (best &&
                  best->radius_ratio >= parameters.radius_ratio_threshold)
                {
                  interpolate_point(old_states,
                                    best->indices,
                                    barycentric_coordinates(best->points[0],
                                                            best->points[1],
                                                            best->points[2],
                                                            p),
                                    parameters.isochoric_treatment,
                                    new_states,
                                    q);
                  ++statistics.n_interpolated;
                  return Outcome::served;
                }
            }

          copy_closest(lowest_closest_index(background, p, nearest), q);
          return Outcome::served;
        }

        TransferStatistics statistics;

      private:
        /**
         * Of the old points closest to @p p, of which @p nearest is one, the
         * one with the lowest index, so that the choice among equally close
         * points does not depend on the triangulation. Equally close points
         * lie on a circle around p that holds no old point inside, so the
         * Delaunay edges between them join them all.
         */
        static unsigned int
        lowest_closest_index(
          const BackgroundTriangulation               &background,
          const CGALPoint                             &p,
          const BackgroundTriangulation::Vertex_handle nearest)
        {
          if (background.dimension() < 1)
            return nearest->info();
          unsigned int lowest = nearest->info();
          std::vector<BackgroundTriangulation::Vertex_handle> found{nearest};
          for (std::size_t k = 0; k < found.size(); ++k)
            {
              auto       neighbour = background.incident_vertices(found[k]);
              const auto first     = neighbour;
              do
                if (!background.is_infinite(neighbour) &&
                    CGAL::compare_distance_to_point(
                      p, neighbour->point(), nearest->point()) == CGAL::EQUAL &&
                    std::find(found.begin(), found.end(), neighbour) ==
                      found.end())
                  {
                    found.push_back(neighbour);
                    lowest = std::min(lowest, neighbour->info());
                  }
              while (++neighbour != first);
            }
          return lowest;
        }

        /// Whether old point @p old_point and new point @p q coincide.
        bool
        coincides(const unsigned int old_point, const std::size_t q) const
        {
          return old_states.positions[old_point].distance(
                   new_states.positions[q]) <= coincidence_distance;
        }

        /// Copy the closest old point @p closest to new point @p q, counted
        /// as coinciding if it does.
        void
        copy_closest(const unsigned int closest, const std::size_t q)
        {
          copy_point(old_states, closest, new_states, q);
          if (coincides(closest, q))
            ++statistics.n_coincident;
          else
            ++statistics.n_closest_point;
        }

        const TransferParameters &parameters;
        const QuadratureStates   &old_states;
        const double              coincidence_distance;
        QuadratureStates         &new_states;
      };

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
    transfer_states(const TransferParameters        &parameters,
                    const QuadratureStates          &old_states,
                    QuadratureStates                &new_states,
                    const std::vector<unsigned int> &coinciding_candidates)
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
      if (!coinciding_candidates.empty() &&
          coinciding_candidates.size() != new_states.n_points())
        throw std::invalid_argument(
          "transfer_states: there must be one coinciding candidate per new "
          "point, or none");

      new_states.allocate();

      const auto bounding_box =
        dealii::BoundingBox<2>(old_states.positions).get_boundary_points();
      const double diameter = bounding_box.first.distance(bounding_box.second);
      PointServer  server(parameters,
                         old_states,
                         parameters.coincidence_tolerance * diameter,
                         new_states);

      // The candidates first: after a remesh most new quadrature points are
      // those of kept cells, and CGAL's queries on points that coincide with
      // triangulation vertices fall back to exact arithmetic.
      std::vector<std::size_t> pending;
      for (std::size_t q = 0; q < new_states.n_points(); ++q)
        if (coinciding_candidates.empty() ||
            !server.copy_if_coincident(coinciding_candidates[q], q))
          pending.push_back(q);

      // A few points, e.g. those of the cells a remesh changed, are served
      // from Delaunay triangulations of the old points around them, whose
      // answers are checked to be those of the triangulation of all old
      // points; doubling the neighbourhood until they are, while it holds
      // less than half of the old points.
      std::vector<std::size_t> for_complete;
      if (8 * pending.size() < old_states.n_points())
        {
          const PointGrid grid(old_states.positions, bounding_box);
          for (unsigned int rings = 3; !pending.empty(); rings *= 2)
            {
              const std::vector<unsigned int> near =
                grid.points_near(new_states.positions, pending, rings);
              if (2 * near.size() > old_states.n_points())
                break;
              const BackgroundTriangulation local_background =
                make_background(old_states.positions, near);
              // The margin covers the round-off of the grid cells and of the
              // circumcenters.
              const double covered_radius =
                (1. - 1e-10) * rings * grid.cell_size();
              BackgroundTriangulation::Face_handle face;
              std::vector<std::size_t>             still_pending;
              for (const std::size_t q : pending)
                switch (server.serve(local_background, covered_radius, face, q))
                  {
                    case Outcome::needs_wider_neighbourhood:
                      still_pending.push_back(q);
                      break;
                    case Outcome::needs_complete_triangulation:
                      for_complete.push_back(q);
                      break;
                    case Outcome::served:
                      break;
                  }
              pending = std::move(still_pending);
            }
        }
      pending.insert(pending.end(), for_complete.begin(), for_complete.end());

      if (!pending.empty())
        {
          std::vector<unsigned int> all(old_states.n_points());
          std::iota(all.begin(), all.end(), 0u);
          const BackgroundTriangulation background =
            make_background(old_states.positions, all);
          BackgroundTriangulation::Face_handle face;
          server.statistics.n_from_complete_triangulation = pending.size();
          for (const std::size_t q : pending)
            server.serve(background,
                         std::numeric_limits<double>::infinity(),
                         face,
                         q);
        }

      return server.statistics;
    }
  } // namespace transfer
} // namespace surfin
