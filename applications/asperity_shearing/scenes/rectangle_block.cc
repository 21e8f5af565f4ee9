#include <surfin/base/input_error.h>
#include <surfin/solid/curve_seeding.h>
#include <surfin/solid/scene.h>

#include <cmath>

namespace surfin
{
  namespace solid
  {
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


    namespace
    {
      const char *const edge_names[4] = {"left", "right", "bottom", "top"};

      std::array<bool, 2>
      parse_components(const std::string &text)
      {
        if (text == "none")
          return {{false, false}};
        if (text == "ux")
          return {{true, false}};
        if (text == "uy")
          return {{false, true}};
        return {{true, true}};
      }
    } // namespace


    void
    RectangleBlock::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.enter_subsection("geometry");
      {
        prm.declare_entry("width",
                          "2",
                          Patterns::Double(),
                          "Extent in x (mm). Must be > 0.");
        prm.declare_entry("height",
                          "1",
                          Patterns::Double(),
                          "Extent in y (mm). Must be > 0.");
        prm.declare_entry("columns",
                          "8",
                          Patterns::Integer(1),
                          "Number of edges along x in the seed grid.");
        prm.declare_entry("rows",
                          "4",
                          Patterns::Integer(1),
                          "Number of edges along y in the seed grid.");
        prm.declare_entry("notch depth",
                          "0",
                          Patterns::Double(0),
                          "Depth (mm) of a slot cut into the left edge at "
                          "mid-height (0: none); the seed points inside it "
                          "are left out.");
        prm.declare_entry("notch height",
                          "0",
                          Patterns::Double(0),
                          "Height (mm) of the slot; at least 3 seed "
                          "spacings, so that the alpha shape opens it.");
        prm.declare_entry(
          "shift rows",
          "true",
          Patterns::Bool(),
          "Shift every other row of points by half an edge and add the two "
          "end points (section 4.1.3.1); gives a regular Delaunay mesh with "
          "few connectivity changes.");
      }
      prm.leave_subsection();

      prm.enter_subsection("boundary conditions");
      {
        const std::string components  = "none|ux|uy|ux uy";
        const char *const defaults[4] = {"ux", "ux", "ux uy", "none"};
        for (unsigned int e = 0; e < 4; ++e)
          prm.declare_entry(edge_names[e],
                            defaults[e],
                            Patterns::Selection(components),
                            std::string("Displacement components fixed to "
                                        "zero on the ") +
                              edge_names[e] + " edge.");
        prm.declare_entry(
          "load type",
          "displacement",
          Patterns::Selection("displacement|traction|shear displacement"),
          "Load on the top edge for 0 <= x <= load end: 'displacement' "
          "prescribes u_y (a frictionless indenter, u_x free), 'traction' "
          "applies a vertical dead load t0 = P.N per reference length, "
          "'shear displacement' prescribes u_x with u_y = 0 (simple shear).");
        prm.declare_entry(
          "periodic sides",
          "false",
          Patterns::Bool(),
          "Tie the displacements of the left and right edges' points at equal "
          "height (periodic images, as the side edges of figure 4.27); the "
          "left and right entries should then fix nothing.");
        prm.declare_entry("load end",
                          "1",
                          Patterns::Double(),
                          "The load acts on the top edge for 0 <= x <= load "
                          "end (mm). Must be in (0, width].");
        prm.declare_entry(
          "load value",
          "-0.2",
          Patterns::Double(),
          "Final value of the load, reached at the end time (linear ramp): "
          "u_y in mm for 'displacement', t_y in MPa for 'traction'.");
      }
      prm.leave_subsection();
    }


    void
    RectangleBlock::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "geometry", [&]() {
        width      = prm.get_double("width");
        height     = prm.get_double("height");
        columns    = prm.get_integer("columns");
        rows       = prm.get_integer("rows");
        shift_rows = prm.get_bool("shift rows");
        require_parameter(width > 0, "width", "must be > 0");
        require_parameter(height > 0, "height", "must be > 0");
        notch_depth  = prm.get_double("notch depth");
        notch_height = prm.get_double("notch height");
        require_parameter(notch_depth < width,
                          "notch depth",
                          "must be smaller than the width");
        require_parameter(notch_depth == 0 ||
                            (notch_height >= 3 * width / columns &&
                             notch_height < height),
                          "notch height",
                          "must lie in [3 seed spacings, height) for a notch");
      });
      in_subsection(prm, "boundary conditions", [&]() {
        for (unsigned int e = 0; e < 4; ++e)
          edge_fixed[e] = parse_components(prm.get(edge_names[e]));
        load_is_traction = prm.get("load type") == "traction";
        load_is_shear    = prm.get("load type") == "shear displacement";
        periodic         = prm.get_bool("periodic sides");
        load_end_x       = prm.get_double("load end");
        load_value       = prm.get_double("load value");
        require_parameter(load_end_x > 0 && load_end_x <= width,
                          "load end",
                          "must lie in (0, geometry/width]");
      });
    }


    void
    RectangleBlock::create_points(remeshing::PointCloud &cloud) const
    {
      const double h   = width / columns;
      const double dy  = height / rows;
      const double tol = 1e-9 * h;
      cloud.resize(0);
      for (unsigned int j = 0; j <= rows; ++j)
        {
          const double              y       = j * dy;
          const bool                shifted = shift_rows && (j % 2 == 1);
          const std::vector<double> xs = row_positions(width, columns, shifted);
          for (const double x : xs)
            {
              if (x < notch_depth - tol &&
                  std::abs(y - 0.5 * height) < 0.5 * notch_height - tol)
                continue;
              std::uint8_t tags = 0;
              if (x < tol)
                tags |= left;
              if (x > width - tol)
                tags |= right;
              if (j == 0)
                tags |= bottom;
              if (j == rows)
                {
                  tags |= top;
                  if (x <= load_end_x + tol)
                    tags |= loaded;
                  if (x < tol)
                    tags |= monitor;
                }
              cloud.add_point(remeshing::Point2(x, y), tags);
            }
        }

      // Dead load: the traction of each reference top edge inside the loaded
      // part goes half to each end point (exact for linear edges).
      if (load_is_traction)
        {
          std::vector<unsigned int> loaded_points;
          for (unsigned int p = 0; p < cloud.size(); ++p)
            if (cloud.boundary_tags[p] & loaded)
              loaded_points.push_back(p);
          std::sort(loaded_points.begin(),
                    loaded_points.end(),
                    [&](unsigned int a, unsigned int b) {
                      return cloud.X[a][0] < cloud.X[b][0];
                    });
          for (std::size_t k = 0; k + 1 < loaded_points.size(); ++k)
            {
              const unsigned int a = loaded_points[k], b = loaded_points[k + 1];
              const double       length = cloud.X[b][0] - cloud.X[a][0];
              cloud.reference_nodal_force[a][1] += 0.5 * load_value * length;
              cloud.reference_nodal_force[b][1] += 0.5 * load_value * length;
            }
        }
    }


    PointCondition
    RectangleBlock::condition(const std::uint8_t tags) const
    {
      PointCondition     result;
      const std::uint8_t edge_tags[4] = {left, right, bottom, top};
      for (unsigned int e = 0; e < 4; ++e)
        if (tags & edge_tags[e])
          for (unsigned int c = 0; c < 2; ++c)
            result.fixed[c] = result.fixed[c] || edge_fixed[e][c];
      if (!load_is_traction && (tags & loaded))
        {
          result.fixed[1] = true;
          if (load_is_shear)
            {
              result.fixed[0]       = true;
              result.final_value[0] = load_value;
            }
          else
            result.final_value[1] = load_value;
        }
      return result;
    }

    namespace
    {
      const SceneRegistration<RectangleBlock>
        registration("rectangle block",
                     "the rubber blocks of 4.1.3 (subsections 'geometry', "
                     "'boundary conditions').",
                     true);
    } // namespace
  }   // namespace solid
} // namespace surfin
