#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <surfin/wear/topography.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace surfin
{
  namespace wear
  {
    /**
     * The microstructure of the tool and the cut-out it defines (thesis
     * 3.2, 3.4.1). x is the sliding direction, y the tool normal (the sheet
     * lies above the tool), z the lateral direction.
     */
    struct ToolSurfaceParameters
    {
      /// "sinusoid", "honeycomb", "measured" or "flat".
      std::string shape = "sinusoid";
      /// lambda_0 of the grooves (mm).
      double wavelength = 0.2;
      /// Amplitude of the grooves (mm): h = A cos(2 pi (x cos a + z sin a)
      /// / lambda_0).
      double amplitude = 0.01;
      /// Sliding angle alpha between x and the wave vector (degrees).
      double sliding_angle = 0.0;
      /// Width of the 3d cut-out where the surface is z-invariant (0 deg and
      /// the flat tool), in mm.
      double invariant_width = 0.02;
      /// The honeycomb (thesis 3.4.2, figure 3.14): spherical-cap dimples
      /// milled with a ball-end cutter of this diameter (mm) to this depth
      /// (mm), their centres on a hexagonal lattice with this pitch (the
      /// distance of neighbouring centres, mm).
      double cutter_diameter = 0.3;
      double dimple_depth    = 0.02;
      double pitch           = 0.14;
      /// Radius of curvature (mm) of the rounded crest where two
      /// neighbouring dimples meet; 0: sharp ridges and rims.
      double edge_radius = 0.0;
      /// Spacing of the samples of h_0 (mm); 0: see
      /// honeycomb_sampling_spacing().
      double sampling_spacing = 0.0;
      /// The measured surface (subsection "measured surface"), read and
      /// made periodic (crop or detrend and blend) when the parameters are
      /// parsed.
      std::shared_ptr<const Topography> measured;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Throws InputError for an angle outside [0, 90], a 2d run with
      /// an angle other than 0, or non-positive lengths.
      void
      parse_parameters(dealii::ParameterHandler &prm, const int dim);

      /// Periodic length lambda of the cut-out in sliding direction x.
      double
      period_x() const;
      /// Lateral periodic length lambda_lat (z).
      double
      period_z() const;
      /// Radius a = sqrt(2 R t - t^2) of a honeycomb dimple at the surface
      /// (R the cutter radius, t the depth).
      double
      dimple_radius() const;
      /// Height w of the smooth minimum that rounds the edges, w = rho s^2
      /// with rho the edge radius and s the caps' slope at the midpoint of
      /// a ridge (at the rim where the dimples do not meet).
      double
      edge_blend_height() const;
      /// The spacing the honeycomb's h_0 is sampled at, on a sheet of
      /// @p element_size: the sampling spacing where it is set, else a
      /// quarter of the edge radius where the edges are rounded (so that
      /// the interpolation follows the construction, whatever the mesh),
      /// else half the element size.
      double
      honeycomb_sampling_spacing(const double element_size) const;
    };

    /**
     * The honeycomb's height at (x, z): the union of the cutter's balls cut
     * into the plane y = 0, h = min(0, min_c [(R - t) - sqrt(R^2 - r_c^2)])
     * over the dimple centres c at distance r_c < a. With an edge radius
     * rho > 0 the minimum is smoothed, h = -w ln(1 + sum_c exp(-h_c / w))
     * over the balls' surfaces h_c (continued above the plane outside
     * r_c = a), w = ToolSurfaceParameters::edge_blend_height(): a ridge
     * between two dimples then has the crest radius rho and lies w ln 2
     * lower, a rim where a dimple meets the unmilled plane is rounded to a
     * radius of 4 w / s_rim^2 and lies w ln 2 below the plane, and h stays
     * within w exp(-d s / w) of the sharp surface at a distance d from the
     * edges (s the slope there). Where a ridge rises to within a few w of
     * the plane, the plane joins the blend and the ridge lies lower still. The
     * lattice has a row of neighbouring centres along x at 0 deg (sliding
     * across the hexagons' edges: lambda = p, lambda_lat = sqrt(3) p) and along
     * z at 30 deg (sliding along them: lambda = sqrt(3) p, lambda_lat = p); a
     * centre lies at the origin.
     */
    double
    honeycomb_height(const ToolSurfaceParameters &parameters,
                     const double                 x,
                     const double                 z);

    /**
     * A rigid tool surface y = h(xi), xi = x in 2d and xi = (x, z) in 3d,
     * over the tool of length 3 lambda (x in [0, 3 lambda]) and exactly
     * periodic in z: the initial structure h_0 lowered by the
     * accumulated wear depth w(xi), which lives on a grid of nodes (spacing
     * about @p grid_spacing, periodic in z) and is interpolated C1-smoothly
     * by cubic Hermite polynomials with central-difference slopes
     * (Catmull-Rom; a tensor product in 3d), so that normals are continuous
     * and exact for the interpolated surface.
     *
     * Worn volume is deposited on the grid with linear (bilinear) weights
     * that sum to one, and the depth of a node is its volume over its
     * projected area, so the volume removed from the tool is exactly the
     * sum of what the contact points deposited. The depth is measured
     * vertically: lowering h by w removes that volume.
     *
     * h_0 is analytical for the sinusoid and the flat tool. The honeycomb's
     * h_0 has ridges (kinks) where neighbouring dimples meet, which the
     * contact's closest-point projection cannot take: it is sampled on a
     * grid over one period (the sampling spacing, periodic in x and z)
     * and interpolated C1 like the wear. Sharp edges are rounded over one
     * sampling spacing, so that the surface changes with the spacing;
     * rounded ones (an edge radius) are sampled finely enough that the
     * interpolation follows the construction. A measured surface is such a
     * grid from its file.
     */
    template <int dim>
    class ToolSurface
    {
    public:
      using SurfacePoint = dealii::Point<dim - 1>;

      /// A wear grid of at most @p grid_spacing; with @p whole_periods its
      /// cells along x are a multiple of 3, so that nodes lie at lambda and
      /// 2 lambda (needed by repeat_middle_period()). The honeycomb's h_0 is
      /// sampled at most parameters.honeycomb_sampling_spacing(@p
      /// element_size) apart (@p element_size: the sheet's l_e).
      ToolSurface(const ToolSurfaceParameters &parameters,
                  const double                 element_size,
                  const double                 grid_spacing,
                  const bool                   whole_periods = false);

      double
      height(const SurfacePoint &xi) const;
      dealii::Tensor<1, dim - 1>
      gradient(const SurfacePoint &xi) const;
      dealii::Tensor<2, dim - 1>
      hessian(const SurfacePoint &xi) const;

      /// The largest initial height (the sheet starts on it).
      double
      top() const;

      /// How far the wear has lowered the surface's highest point: the
      /// largest h_0 less the largest h, both sampled on a grid four times
      /// finer than the wear grid (0 on the new tool).
      double
      lowering_of_highest_point() const;

      /// The surface point xi of a point @p x of space (drops y).
      static SurfacePoint
      surface_coordinates(const dealii::Point<dim> &x);

      /// The point (xi, h(xi)) in space.
      dealii::Point<dim>
      point(const SurfacePoint &xi) const;

      /// Cells of the wear grid: n_x along the 3 lambda in x, n_z (periodic)
      /// along lambda_lat (1 in 2d).
      std::array<unsigned int, 2>
      grid_cells() const
      {
        return {{n_x, n_z}};
      }

      /// The elastic deflection delta of the surface at the grid nodes
      /// (ElasticTool); the surface is h_0 - w + delta, delta interpolated
      /// like the wear. Empty for the rigid tool.
      void
      set_deflection(const std::vector<double> &delta);

      /// Number of wear grid nodes; their coordinates and projected areas.
      unsigned int
      n_grid_nodes() const
      {
        return wear_depth_values.size();
      }
      SurfacePoint
      grid_node(const unsigned int i) const;
      double
      grid_node_area(const unsigned int i) const;

      /// The grid nodes around @p xi and their linear (bilinear) weights,
      /// which sum to one (in 2d the last two weights are zero).
      std::array<std::pair<unsigned int, double>, 4>
      deposit_weights(const SurfacePoint &xi) const;

      /// Adds @p volume at @p xi to @p nodal_volume (size n_grid_nodes())
      /// with deposit_weights().
      void
      deposit(const SurfacePoint  &xi,
              const double         volume,
              std::vector<double> &nodal_volume) const;

      /// The accumulated wear depth of every grid node.
      const std::vector<double> &
      wear_depth() const
      {
        return wear_depth_values;
      }
      /// @p nodal (a value per grid node) with the values of the middle
      /// period [lambda, 2 lambda) repeated over the three periods. Needs a
      /// grid built with whole_periods.
      std::vector<double>
      repeat_middle_period(const std::vector<double> &nodal) const;

      /// Adds @p increment (depth per node) to the wear depth.
      void
      add_wear(const std::vector<double> &increment);
      /// Replaces the wear depth (restart).
      void
      set_wear(const std::vector<double> &depth);

      /// Sum of depth x area over the grid: the total worn volume.
      double
      worn_volume() const;

      const ToolSurfaceParameters &
      parameters() const
      {
        return prm;
      }

    private:
      ToolSurfaceParameters prm;
      double                length;
      unsigned int          n_x, n_z;
      double                h_x, h_z;
      std::vector<double>   wear_depth_values;
      std::vector<double>   deflection_values;
      /// The sampled h_0 (honeycomb, measured): nodes over one period,
      /// periodic in x and z; empty for the analytical shapes.
      std::vector<double> initial_values;
      unsigned int        n0_x = 1, n0_z = 1;
      double              h0_x = 1.0, h0_z = 1.0;
      double              top_height = 0.0;

      double
      initial_height(const SurfacePoint &xi,
                     const unsigned int  derivative,
                     const unsigned int  a = 0,
                     const unsigned int  b = 0) const;

      /// Interpolated lowering w - delta of the surface and its
      /// derivatives: order 0 value, 1 the gradient component a, 2 the
      /// hessian component (a, b).
      double
      interpolated_lowering(const SurfacePoint &xi,
                            const unsigned int  order,
                            const unsigned int  a = 0,
                            const unsigned int  b = 0) const;
    };
  } // namespace wear
} // namespace surfin
