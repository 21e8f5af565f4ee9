#pragma once

#include <deal.II/base/parameter_handler.h>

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
     * A rectangle [0, width] x [0, height] of rows x columns edges, every
     * other row of points shifted by half an edge with end points added
     * (section 4.1.3.1), so that the Delaunay mesh is regular. Edge tags:
     * left, right, bottom, top; the part 0 <= x <= load end of the top edge
     * carries the load: a prescribed vertical displacement (an indenter, u_x
     * free), a vertical dead-load traction t0 = P.N given as nodal forces
     * of the reference edges, or a horizontal displacement with u_y = 0
     * (simple shear, with periodic side edges a homogeneous state). The
     * monitored point is the top-left corner. Optionally a slot (a notch) is
     * cut into the left edge at mid-height.
     */
    class RectangleBlock : public Scene
    {
    public:
      /// Declares subsections "geometry" and "boundary conditions".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      PointCondition
      condition(const std::uint8_t tags) const override;
      std::uint8_t
      reaction_tag() const override
      {
        return loaded;
      }
      std::uint8_t
      monitor_tag() const override
      {
        return monitor;
      }

      bool
      periodic_sides() const override
      {
        return periodic;
      }

      /// The length of one edge of the seed grid.
      double
      seed_length() const
      {
        return width / columns;
      }

    private:
      double       width      = 2.0;
      double       height     = 1.0;
      unsigned int columns    = 8;
      unsigned int rows       = 4;
      bool         shift_rows = true;

      /// Constrained components of the four edges.
      std::array<std::array<bool, 2>, 4> edge_fixed{};
      bool                               load_is_traction = false;
      /// The loaded part of the top edge is moved in x (u_y = 0) instead.
      bool load_is_shear = false;
      /// Whether the left and right edges are periodic images.
      bool   periodic   = false;
      double load_end_x = 1.0;
      double load_value = -0.2;
      /// A slot cut into the left edge at mid-height (no points in
      /// x < notch depth, |y - height / 2| < notch height / 2).
      double notch_depth  = 0.0;
      double notch_height = 0.0;
    };


    /**
     * Cook's membrane: the quadrilateral with corners (0, 0), (48, 44),
     * (48, 60), (0, 44) mm (section 4.5.1), seeded with an n x n grid of the
     * bilinear map of the unit square, the left edge clamped and a vertical
     * dead load of given total force (per unit thickness) on the right edge,
     * distributed as a uniform traction: each right-edge segment's share goes
     * half to each end point (1/n of the total at inner nodes, 1/(2n) at the
     * corners, as in the thesis). Reported: the vertical reaction of the
     * clamped edge and the vertical displacement of the tip (48, 60).
     */
    class CooksMembrane : public Scene
    {
    public:
      /// Declares subsection "Cook's membrane".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      PointCondition
      condition(const std::uint8_t tags) const override;
      std::uint8_t
      reaction_tag() const override
      {
        return left;
      }
      std::uint8_t
      monitor_tag() const override
      {
        return monitor;
      }

    private:
      unsigned int elements_per_side = 16;
      double       total_load        = 1.0;
    };


    /**
     * Two blocks stacked on each other, for contact between bodies: the
     * lower block [0, width] x [0, lower height] (body 0) and the upper block
     * [0, width] x [lower height + initial gap, lower height + initial gap +
     * upper height] (body 1), each
     * seeded with its own grid of columns x rows cells (the grids need not
     * match at the interface). The bottom edge is fixed in y, the top edge
     * moves in y by the top displacement (linear ramp), and the left
     * corners of both edges are fixed in x; everything else is free, so
     * that a homogeneous material gives a homogeneous state (the contact
     * patch test). Alternatively the bottom and top edges are held in x,
     * the top moved by a horizontal displacement (sliding under
     * friction). Reported: the vertical reaction of the top edge and the
     * vertical displacement of its left corner.
     */
    class ContactBlocks : public Scene
    {
    public:
      /// Declares subsection "contact blocks".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      PointCondition
      condition(const std::uint8_t tags) const override;
      std::uint8_t
      reaction_tag() const override
      {
        return top;
      }
      std::uint8_t
      monitor_tag() const override
      {
        return monitor;
      }

    private:
      double                      width            = 1.0;
      std::array<double, 2>       heights          = {{1.0, 1.0}};
      std::array<unsigned int, 2> columns          = {{10, 11}};
      std::array<unsigned int, 2> rows             = {{10, 11}};
      double                      initial_gap      = 0.0;
      double                      top_displacement = -0.1;
      /// Whether the bottom and top edges are held in x (the top moved by
      /// top_displacement_x), else only their left corners (at x = 0).
      bool   edges_held_in_x    = false;
      double top_displacement_x = 0.0;
    };


    /**
     * A cylinder of radius R pressed onto a block (the NAFEMS roller of
     * code_aster SSNP154), as a half model with the symmetry line x = 0:
     * body 0 is the block [0, half width] x [-height, 0], body 1 the quarter
     * disk of centre (0, R) below y = R, touching the block at the origin.
     * Points are seeded with the spacing h = h_0 + g r (r the distance from
     * the origin) on the boundaries and on rings around the origin, so that
     * the contact zone is resolved finely and the far field coarsely.
     * Symmetry u_x = 0 on x = 0 (tag left), the block's bottom fixed (tag
     * bottom), the cylinder's top edge y = R moved in y by the top
     * displacement (tag top, linear ramp). Reported: the vertical reaction
     * of the top edge (half the load) and u_y of its point on x = 0.
     * As a full model (for tangential loads, which are not symmetric) the
     * block spans [-half width, half width], the cylinder is the half disk
     * below y = R, and the top edge moves sideways after it moved down.
     */
    class CylinderOnBlock : public Scene
    {
    public:
      /// Declares subsection "cylinder on block".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      PointCondition
      condition(const std::uint8_t tags) const override;
      std::uint8_t
      reaction_tag() const override
      {
        return top;
      }
      std::uint8_t
      monitor_tag() const override
      {
        return monitor;
      }

    private:
      double radius           = 50.0;
      double half_width       = 100.0;
      double height           = 200.0;
      double contact_spacing  = 0.25;
      double growth           = 0.03;
      double top_displacement = -1.55;
      /// The whole roller (x from -half width to half width, no symmetry
      /// line) with a tangential displacement of the top edge after the
      /// normal one (the normal one ramps up over the first normal stage
      /// fraction of the time, the tangential one over the rest).
      bool   full_model              = false;
      double tangential_displacement = 0.0;
      double normal_stage            = 1.0;
    };


    /**
     * Two periodic cut-outs of surfaces with one sinusoidal asperity each,
     * sheared off against each other (section 4.5.2, figure 4.27; the
     * figure's dimensions are not in the text, so the geometry is a
     * reconstruction: doc/pfem_solid.md and the scene's .prm say which and
     * why). Body 0, the substrate, spans [0, period] x [0, substrate height]
     * with the asperity y = h_s + A (1 + cos(2 pi (x - x_0) / w)) / 2 for
     * |x - x_0| <= w / 2 on top; body 1, the counter body, hangs above it
     * with its asperity pointing down, its tip the interference below the
     * substrate asperity's crest and its flat part as far above the crest,
     * and is upper thickness thick above that. Seeds: the seed size
     * everywhere, growing linearly to the substrate edge seed size towards
     * the substrate's bottom below the grading height. The substrate's
     * bottom is fixed (tag bottom), the counter body's top edge (tag top)
     * moves by the top displacement in x (linear ramp over the end time)
     * with u_y = 0, and the side edges of each body are periodic images.
     * Reported: the horizontal (and vertical) reaction of the top edge and
     * u_y of its left corner.
     */
    class AsperityPair : public Scene
    {
    public:
      /// Declares subsection "asperity pair".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      PointCondition
      condition(const std::uint8_t tags) const override;
      std::uint8_t
      reaction_tag() const override
      {
        return top;
      }
      std::uint8_t
      monitor_tag() const override
      {
        return monitor;
      }
      bool
      periodic_sides() const override
      {
        return true;
      }

      /// Height of the substrate's surface at @p x.
      double
      substrate_surface(const double x) const;
      /// Height of the counter body's surface at @p x.
      double
      counter_surface(const double x) const;

    private:
      double period                   = 20.0;
      double substrate_height         = 5.0;
      double asperity_height          = 2.5;
      double asperity_width           = 10.0;
      double substrate_asperity_x     = 12.5;
      double counter_asperity_x       = 8.5;
      double interference             = 1.25;
      double upper_thickness          = 7.5;
      double seed_size                = 0.5;
      double substrate_edge_seed_size = 2.0;
      double grading_height           = 3.0;
      double top_displacement         = 4.0;
    };


    /// Declares "scene/type" and the parameters of every scene.
    void
    declare_scene_parameters(dealii::ParameterHandler &prm);

    /// The scene chosen by "scene/type", with its parameters read.
    std::unique_ptr<Scene>
    create_scene(dealii::ParameterHandler &prm);
  } // namespace solid
} // namespace surfin
