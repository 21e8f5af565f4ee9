#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/deposition/stream_geometry.h>
#include <surfin/materials/phase_mixture.h>
#include <surfin/remeshing/connection_zone.h>
#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace surfin
{
  namespace deposition
  {
    /**
     * Dirichlet conditions of one point of a deposition scene: displacement
     * component c is held at its initial placement where fixed[c] (c = 0,
     * 1), the temperature at @p temperature where fixed[2].
     */
    struct FieldCondition
    {
      std::array<bool, 3> fixed       = {{false, false, false}};
      double              temperature = 0.0;
    };

    /**
     * A scene of the deposition program: the initial points with their
     * groups (remeshing::plate_group, stream_group), tags and temperatures,
     * the conditions attached to the tags (so that they survive remeshing),
     * the part each element group belongs to, which boundary edges lose heat,
     * and an external volumetric heat source.
     */
    class DepositionScene
    {
    public:
      virtual ~DepositionScene() = default;

      /// Read and check the scene's parameters (from the top level of
      /// @p prm: subsection "scene" and what the scene takes from others).
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /// The points with their initial temperatures (into @p cloud).
      virtual void
      create_points(remeshing::PointCloud &cloud) const = 0;

      /// The conditions of a point with boundary tags @p tags.
      virtual FieldCondition
      condition(const std::uint8_t tags) const = 0;

      /// The phase and initial temperature of the elements of @p group.
      virtual materials::PartState
      part(const remeshing::ElementGroup group) const = 0;

      /// Whether the boundary edge between points with tags @p tags_a and
      /// @p tags_b exchanges heat with the surroundings (not on a symmetry
      /// line or a cut).
      virtual bool
      loses_heat(const std::uint8_t tags_a,
                 const std::uint8_t tags_b) const = 0;

      /// The mean of the external volumetric heat source r_ext (W/mm^3) over
      /// the step from @p start to @p end, so that a step across a jump of
      /// the source receives the energy of the source curve.
      virtual double
      external_heat_source(const double start, const double end) const = 0;

      /// Whether plate and stream are meshed together with a connection zone
      /// (section 5.2); otherwise all points form one body.
      virtual bool
      has_connection_zone() const = 0;
    };


    /**
     * The one-element example of figure 5.2 (thesis 5.1.4): one TRI3
     * element of baseplate material (the part starts solid), corners
     * (0, 0), (width, 0), (0, height); the bottom edge slides on the ground
     * (u_y = 0), the left edge on a symmetry line (u_x = 0), so that the
     * molten element can spread under gravity. A constant volumetric heat
     * source acts until the heating end time; the hypotenuse loses heat by
     * convection and radiation. Figure 5.2a is not in the text; its size,
     * the initial temperature and the shape of the source curve are
     * reconstructed (doc/ded_deposition.md).
     */
    class OneElementScene : public DepositionScene
    {
    public:
      /// Declares subsection "one element".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      FieldCondition
      condition(const std::uint8_t tags) const override;
      materials::PartState
      part(const remeshing::ElementGroup group) const override;
      bool
      loses_heat(const std::uint8_t tags_a,
                 const std::uint8_t tags_b) const override;
      double
      external_heat_source(const double start, const double end) const override;
      bool
      has_connection_zone() const override
      {
        return false;
      }

    private:
      double width               = 1.0;
      double height              = 1.0;
      double initial_temperature = 1150.0;
      double heat_source         = 50.0;
      double heating_end_time    = 100.0;
    };


    /**
     * The reference case of thesis 5.3.4: the half model of figure 5.4 (a
     * baseplate section and the elliptical stream cross section of the
     * process, (5.47)-(5.50)), the plate bottom fixed and held at the
     * ambient temperature (a heat sink), u_x = 0 on the symmetry line; the
     * stream starts molten at its temperature with the impact velocity.
     * Heat is lost on the free surfaces (not on the symmetry line, the plate
     * bottom or the cut side of the plate).
     */
    class EllipticalStreamScene : public DepositionScene
    {
    public:
      /// Declares subsections "process", "geometry" and "temperatures".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      FieldCondition
      condition(const std::uint8_t tags) const override;
      materials::PartState
      part(const remeshing::ElementGroup group) const override;
      bool
      loses_heat(const std::uint8_t tags_a,
                 const std::uint8_t tags_b) const override;
      double
      external_heat_source(const double, const double) const override
      {
        return 0.0;
      }
      bool
      has_connection_zone() const override
      {
        return true;
      }

    private:
      ProcessParameters  process;
      DepositionGeometry geometry;
      double             melt_density       = 6.8e-3;
      double             plate_temperature  = 25.0;
      double             stream_temperature = 1738.0;
    };


    /**
     * A viscous gravity current (Huppert 1982): a rectangle of isothermal
     * melt, [0, half width] x [0, height] with the symmetry line x = 0,
     * spreads under gravity over a rigid floor with no slip. The floor is
     * two rows of fixed points (plate group) under the whole run-out; the
     * melt's lowest row of points is one seed above it, so that the
     * connection zone (stream material) fills the bottom layer of the
     * rectangle from the start. Nothing loses heat and floor and melt start
     * at the same temperature, above the melt range: the temperature cannot
     * matter. An independent check of the deposition solver's flow (the
     * front x_N(t) = 1.411 (g q^3 t / (3 nu))^(1/5) of the similarity
     * solution).
     */
    class GravityCurrentScene : public DepositionScene
    {
    public:
      /// Declares subsection "gravity current".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      FieldCondition
      condition(const std::uint8_t tags) const override;
      materials::PartState
      part(const remeshing::ElementGroup group) const override;
      bool
      loses_heat(const std::uint8_t, const std::uint8_t) const override
      {
        return false;
      }
      double
      external_heat_source(const double, const double) const override
      {
        return 0.0;
      }
      bool
      has_connection_zone() const override
      {
        return true;
      }

    private:
      double half_width   = 1.0;
      double height       = 0.5;
      double seed         = 0.05;
      double floor_length = 4.0;
      double temperature  = 1800.0;
    };


    /// Declares "scene/type" and the parameters of every scene.
    void
    declare_scene_parameters(dealii::ParameterHandler &prm);

    /// The scene chosen by "scene/type", with its parameters read.
    std::unique_ptr<DepositionScene>
    create_scene(dealii::ParameterHandler &prm);
  } // namespace deposition
} // namespace surfin
