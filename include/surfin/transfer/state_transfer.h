#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <vector>

namespace surfin
{
  namespace transfer
  {
    /// The two transfer schemes of section 2.4.2.
    enum class Method
    {
      /// CPM: copy from the closest old quadrature point.
      closest_point,
      /// BTM: interpolate in a background Delaunay triangulation of the old
      /// quadrature points.
      background_triangle
    };

    /// How BTM interpolates deformation-like tensors (section 4.1.3).
    enum class IsochoricTreatment
    {
      /// ISO0: plain component-wise interpolation.
      iso0,
      /// ISO1: F_vol = J^{1/3} and F_iso = J^{-1/3} F interpolated separately,
      /// F = (interpolated J^{1/3}) (interpolated F_iso). Where all J = 1
      /// this is ISO0, so det F = 1 is not preserved.
      iso1,
      /// ISO2: log U and log R of F = R U interpolated, (2.59)-(2.60), so that
      /// det F = exp(sum_A N^A ln J_A); in particular det F = 1 is preserved.
      iso2
    };

    /// What a stored tensor is, and so how it is interpolated.
    enum class TensorKind
    {
      /// A deformation gradient (det > 0): interpolated with the chosen
      /// IsochoricTreatment.
      deformation,
      /// A deformation with det = 1 by construction (the plastic F_p of
      /// section 4.4): always interpolated with ISO2, which keeps det = 1
      /// whatever the treatment chosen for the other tensors.
      isochoric_deformation,
      /// Any other tensor: plain component-wise interpolation.
      plain
    };

    /// What a stored scalar is, and so how it is interpolated.
    enum class ScalarKind
    {
      /// Plain linear interpolation.
      plain,
      /// A volume ratio J > 0, interpolated like the volumetric part of a
      /// deformation: linear (ISO0), linear in J^{1/3} (ISO1), linear in
      /// ln J (ISO2).
      volume_ratio
    };

    /**
     * State variables at a set of 2d quadrature points: point q holds
     * tensors[q * n_tensors() + k] and scalars[q * n_scalars() + k].
     * Tensors are 3x3 (plane strain keeps the out-of-plane component).
     */
    struct QuadratureStates
    {
      std::vector<TensorKind>           tensor_kinds;
      std::vector<ScalarKind>           scalar_kinds;
      std::vector<dealii::Point<2>>     positions;
      std::vector<dealii::Tensor<2, 3>> tensors;
      std::vector<double>               scalars;

      unsigned int
      n_tensors() const
      {
        return tensor_kinds.size();
      }
      unsigned int
      n_scalars() const
      {
        return scalar_kinds.size();
      }
      std::size_t
      n_points() const
      {
        return positions.size();
      }
      /// Size tensors and scalars for the current positions (zero-filled).
      void
      allocate();
    };

    struct TransferParameters
    {
      Method             method              = Method::closest_point;
      IsochoricTreatment isochoric_treatment = IsochoricTreatment::iso2;
      /// Background triangles with r_in / r_circum below this are not used
      /// for interpolation, (2.58).
      double radius_ratio_threshold = 0.005;
      /// New and old points closer than this times the diameter of the
      /// bounding box of the old points coincide (data copied bitwise).
      double coincidence_tolerance = 1e-10;

      /// Declares "method" (CPM|BTM-ISO0|BTM-ISO1|BTM-ISO2) in the current
      /// subsection, plus the two thresholds.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// How the points of the last transfer were served; each new point is
    /// counted once. Coinciding points count as n_coincident for CPM too.
    struct TransferStatistics
    {
      std::size_t n_coincident    = 0;
      std::size_t n_interpolated  = 0;
      std::size_t n_closest_point = 0;
      /// Of all these, the points served from the Delaunay triangulation of
      /// all old points, not from a candidate or a local one.
      std::size_t n_from_complete_triangulation = 0;
    };

    /**
     * Transfer all state variables from @p old_states to the positions of
     * @p new_states (which must have the same kinds; its data is allocated
     * and overwritten). CPM copies from the closest old point. BTM copies
     * bitwise where an old point coincides, interpolates linearly (2.56) in
     * the containing triangle of the Delaunay triangulation of the old points,
     * and copies from the closest old point outside the hull of the old
     * points or where that triangle fails (2.58). Point location and nearest
     * neighbours use CGAL.
     *
     * @p coinciding_candidates, if not empty, names for each new point an old
     * point that may coincide with it (after a remesh: the same quadrature
     * point of a cell the remesh kept), or an index beyond the old points.
     * A candidate within the coincidence distance is copied without a search.
     * When only a few new points remain, they are served from triangulations
     * of the old points around them, each answer checked to be that of the
     * triangulation of all old points (the containing triangle's circumcircle
     * and the closest point lie within the neighbourhood), the neighbourhood
     * doubled where it is not, and the complete triangulation built only for
     * the points where that does not settle it (outside the hull, slivers).
     * Where four old points lie on one circle, the Delaunay triangulation is
     * not unique, and the two ways may choose different triangles; where old
     * points share a position, they may keep different ones of them.
     *
     * If the old points span no triangle (fewer than three, or all on one
     * line), BTM copies from the closest old point as well; the closest-point
     * search is then linear in the number of old points. Of old points at
     * identical positions only one serves.
     *
     * Throws std::invalid_argument if the kinds differ, if there are no old
     * points, if the old data do not match the old positions and kinds, or if
     * there are candidates but not one per new point; std::domain_error (from
     * the interpolation) if ISO1 or ISO2 meets det F <= 0 or J <= 0.
     */
    TransferStatistics
    transfer_states(
      const TransferParameters        &parameters,
      const QuadratureStates          &old_states,
      QuadratureStates                &new_states,
      const std::vector<unsigned int> &coinciding_candidates = {});

    /**
     * Interpolate three deformation gradients with weights (summing to 1)
     * according to @p treatment. Exposed for tests.
     *
     * For ISO2 the rotation vectors theta n of the three R are first moved to
     * the representative theta n or (theta - 2 pi) n closest to that of the
     * largest weight, so that rotations near 180 degrees, whose rotation
     * vectors may point in opposite directions, interpolate to a rotation
     * near them. Interpolating rotations far apart (more than 180 degrees
     * between them) is ambiguous with any choice.
     *
     * Throws std::domain_error for ISO1 and ISO2 if some det F <= 0.
     */
    dealii::Tensor<2, 3>
    interpolate_deformation(const std::array<dealii::Tensor<2, 3>, 3> &F,
                            const std::array<double, 3>               &weights,
                            const IsochoricTreatment treatment);

    /// Interpolate three volume ratios according to @p treatment. Throws
    /// std::domain_error for ISO1 and ISO2 if some J <= 0.
    double
    interpolate_volume_ratio(const std::array<double, 3> &J,
                             const std::array<double, 3> &weights,
                             const IsochoricTreatment     treatment);
  } // namespace transfer
} // namespace surfin
