#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/base/component_registry.h>
#include <surfin/remeshing/point_cloud.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

namespace surfin
{
  namespace solid
  {
    /**
     * Dirichlet conditions of one point: component c is fixed where
     * fixed[c], with the total displacement final_value[c] * load factor.
     * The load factor of component c rises linearly from 0 to 1 while the
     * time runs through the fractions ramp[c] of the end time (staged
     * loads: first the normal, then the tangential displacement).
     */
    struct PointCondition
    {
      std::array<bool, 2>                  fixed       = {{false, false}};
      std::array<double, 2>                final_value = {{0.0, 0.0}};
      std::array<std::array<double, 2>, 2> ramp        = {
               {{{0.0, 1.0}}, {{0.0, 1.0}}}};

      bool
      any() const
      {
        return fixed[0] || fixed[1];
      }
    };

    /**
     * A scene: the initial point cloud of a body, its boundary tags, the
     * Dirichlet conditions attached to the tags, dead-load nodal forces, and
     * which points are monitored. Conditions belong to tags, not to point
     * indices, so they survive remeshing.
     */
    class Scene
    {
    public:
      /// Boundary tags of the scenes' points (bits of
      /// PointCloud::boundary_tags).
      enum Tag : std::uint8_t
      {
        left    = 1u << 0,
        right   = 1u << 1,
        bottom  = 1u << 2,
        top     = 1u << 3,
        loaded  = 1u << 4,
        monitor = 1u << 5
      };

      virtual ~Scene() = default;

      /// Read and check the scene's own parameters.
      virtual void
      parse_parameters(dealii::ParameterHandler &prm) = 0;

      /// Points with tags and reference nodal forces (full load).
      virtual void
      create_points(remeshing::PointCloud &cloud) const = 0;

      /// Dirichlet conditions of a point with boundary tags @p tags.
      virtual PointCondition
      condition(const std::uint8_t tags) const = 0;

      /// Tag of the points whose summed vertical reaction force is reported.
      virtual std::uint8_t
      reaction_tag() const = 0;

      /// Tag of the point whose vertical displacement is reported.
      virtual std::uint8_t
      monitor_tag() const = 0;

      /// Whether the left and right side edges of each body are periodic
      /// images (figure 4.27): the displacements of opposite points are
      /// tied equal.
      virtual bool
      periodic_sides() const
      {
        return false;
      }
    };


    /**
     * The scenes, chosen by name in "scene/type". The scenes of
     * asperity_shearing live in its application folder
     * (applications/asperity_shearing/scenes, one file each) and register
     * themselves with a SceneRegistration object in their file; a program
     * that runs them links that folder's scene library.
     */
    base::ComponentRegistry<Scene> &
    scene_registry();

    /// Registers a scene by name (base::Registration): an object of this
    /// type at namespace scope in the scene's file. The scene's static
    /// declare_parameters() declares its parameters at the top level of the
    /// parameter file.
    template <typename SceneType>
    using SceneRegistration = base::Registration<SceneType, &scene_registry>;

    /// Declares "scene/type" and the parameters of every registered scene.
    void
    declare_scene_parameters(dealii::ParameterHandler &prm);

    /// The scene chosen by "scene/type", with its parameters read.
    std::unique_ptr<Scene>
    create_scene(dealii::ParameterHandler &prm);
  } // namespace solid
} // namespace surfin
