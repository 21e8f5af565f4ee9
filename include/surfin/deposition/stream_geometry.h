#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/remeshing/point_cloud.h>

#include <cstdint>

namespace surfin
{
  namespace deposition
  {
    /// The DED-LB process that sets the melt stream (section 5.3.1), units
    /// g-mm-ms (so m/s = mm/ms).
    struct ProcessParameters
    {
      /// Vertical beam velocity v_z (3.58 m/s measured).
      double beam_velocity = 3.58;
      /// Feed velocity v_x (24 m/min, mitigated from 1 m/min).
      double feed_velocity = 0.4;
      /// Mass flow rate m_dot_f (290 g/min, mitigated from 12 g/min).
      double mass_flow_rate = 290.0 / 60000.0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// The elliptical cross section of the inclined melt cylinder in the
    /// 2d cutting plane.
    struct StreamCrossSection
    {
      /// d_b of (5.50).
      double beam_diameter = 0.0;
      /// w_e = d_b and h_e = d_b v_z / v_x of (5.47).
      double width = 0.0, height = 0.0;
    };

    /// (5.47)-(5.50) with the melt density @p melt_density.
    StreamCrossSection
    stream_cross_section(const ProcessParameters &process,
                         const double             melt_density);

    /// Boundary tags of the deposition points (bits of
    /// PointCloud::boundary_tags).
    enum DepositionTag : std::uint8_t
    {
      /// On the symmetry line x = 0 (u_x = 0).
      symmetry = 1u << 0,
      /// The bottom of the plate: fixed and a heat sink.
      plate_bottom = 1u << 1,
      /// The far side of the plate section.
      plate_side = 1u << 2
    };

    /**
     * The half model of figure 5.4, reconstructed (the figure's dimensions
     * are not in the text; doc/ded_deposition.md says how): a baseplate
     * section [0, plate width] x [-plate depth, 0] seeded on a structured
     * grid of the coarse seed, refined to the fine seed in
     * [0, fine width] x [-fine depth, 0] under the impact (the coarse grid
     * is every other point of the fine one, so the two join without
     * gaps), and the half ellipse of the stream cross section, x >= 0,
     * its lowest point at the height initial gap above the plate: points
     * on the arc every stream seed, inside a square grid of the stream
     * seed kept half a seed away from the arc.
     */
    struct DepositionGeometry
    {
      double plate_width       = 2.0;
      double plate_depth       = 0.35;
      double plate_coarse_seed = 0.05;
      double plate_fine_seed   = 0.025;
      double fine_width        = 0.6;
      double fine_depth        = 0.1;
      double stream_seed       = 0.0125;
      double initial_gap       = 0.025;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads them; an InputError where the fine region does not fit in
      /// the plate or the seeds are not multiples of each other.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * Appends the plate points (group remeshing::plate_group, tags
     * symmetry / plate_bottom / plate_side) and the stream points (group
     * remeshing::stream_group, tag symmetry on x = 0) of @p geometry and
     * @p stream to @p cloud. Returns the number of plate points.
     */
    unsigned int
    create_deposition_points(const DepositionGeometry &geometry,
                             const StreamCrossSection &stream,
                             remeshing::PointCloud    &cloud);
  } // namespace deposition
} // namespace surfin
