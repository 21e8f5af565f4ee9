#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/base/component_registry.h>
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
     * The scenes, chosen by name in "scene/type". The scenes of
     * ded_deposition live in its application folder
     * (applications/ded_deposition/scenes, one file each) and register
     * themselves with a SceneRegistration object in their file; a program
     * that runs them links that folder's scene library.
     */
    base::ComponentRegistry<DepositionScene> &
    scene_registry();

    /// Registers a scene by name (base::Registration): an object of this
    /// type at namespace scope in the scene's file. The scene's static
    /// declare_parameters() declares its parameters in the subsection "scene".
    template <typename SceneType>
    using SceneRegistration = base::Registration<SceneType, &scene_registry>;

    /// Declares "scene/type" and the parameters of every registered scene.
    void
    declare_scene_parameters(dealii::ParameterHandler &prm);

    /// The scene chosen by "scene/type", with its parameters read.
    std::unique_ptr<DepositionScene>
    create_scene(dealii::ParameterHandler &prm);
  } // namespace deposition
} // namespace surfin
