#include <surfin/base/input_error.h>
#include <surfin/solid/scene.h>

namespace surfin
{
  namespace solid
  {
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


    namespace
    {
      const char *const block_names[2] = {"lower", "upper"};
    }


    void
    ContactBlocks::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.enter_subsection("contact blocks");
      prm.declare_entry("width",
                        "1",
                        Patterns::Double(),
                        "Extent of both blocks in x (mm). Must be > 0.");
      for (unsigned int b = 0; b < 2; ++b)
        {
          const std::string name = block_names[b];
          prm.declare_entry(name + " height",
                            "1",
                            Patterns::Double(),
                            "Extent of the " + name +
                              " block in y (mm). Must be > 0.");
          prm.declare_entry(name + " columns",
                            b == 0 ? "10" : "11",
                            Patterns::Integer(1),
                            "Cells of the " + name +
                              " block's seed grid along x.");
          prm.declare_entry(name + " rows",
                            b == 0 ? "10" : "11",
                            Patterns::Integer(1),
                            "Cells of the " + name +
                              " block's seed grid along y.");
        }
      prm.declare_entry("initial gap",
                        "0",
                        Patterns::Double(),
                        "Distance between the blocks at the start (mm); "
                        "negative values make them overlap, which the "
                        "program refuses.");
      prm.declare_entry("held in x",
                        "left corners",
                        Patterns::Selection(
                          "left corners|bottom and top edges"),
                        "left corners: only the left ends of the bottom and "
                        "top edges are fixed in x (homogeneous states); "
                        "bottom and top edges: both edges are held in x, the "
                        "top one moved by the top displacement x.");
      prm.declare_entry("top displacement x",
                        "0",
                        Patterns::Double(),
                        "Final u_x of the top edge (mm) when the edges are "
                        "held in x (linear ramp, with the vertical one).");
      prm.declare_entry("top displacement",
                        "-0.1",
                        Patterns::Double(),
                        "Final u_y of the top edge (mm), reached at the end "
                        "time (linear ramp).");
      prm.leave_subsection();
    }


    void
    ContactBlocks::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "contact blocks", [&]() {
        width = prm.get_double("width");
        require_parameter(width > 0, "width", "must be > 0");
        for (unsigned int b = 0; b < 2; ++b)
          {
            const std::string name = block_names[b];
            heights[b]             = prm.get_double(name + " height");
            columns[b]             = prm.get_integer(name + " columns");
            rows[b]                = prm.get_integer(name + " rows");
            require_parameter(heights[b] > 0, name + " height", "must be > 0");
          }
        initial_gap        = prm.get_double("initial gap");
        top_displacement   = prm.get_double("top displacement");
        edges_held_in_x    = prm.get("held in x") == "bottom and top edges";
        top_displacement_x = prm.get_double("top displacement x");
        require_parameter(edges_held_in_x || top_displacement_x == 0.0,
                          "top displacement x",
                          "is given, but the top edge is held in x only with "
                          "held in x = bottom and top edges");
      });
    }


    void
    ContactBlocks::create_points(remeshing::PointCloud &cloud) const
    {
      cloud.resize(0);
      for (unsigned int b = 0; b < 2; ++b)
        {
          const double y0 = b == 0 ? 0.0 : heights[0] + initial_gap;
          for (unsigned int j = 0; j <= rows[b]; ++j)
            for (unsigned int i = 0; i <= columns[b]; ++i)
              {
                std::uint8_t tags = 0;
                if (i == 0)
                  tags |= left;
                if (i == columns[b])
                  tags |= right;
                if (b == 0 && j == 0)
                  tags |= bottom;
                if (b == 1 && j == rows[b])
                  tags |= top | (i == 0 ? monitor : 0);
                const unsigned int p =
                  cloud.add_point(remeshing::Point2(width * i / columns[b],
                                                    y0 +
                                                      heights[b] * j / rows[b]),
                                  tags);
                cloud.group[p] = b;
              }
        }
    }


    PointCondition
    ContactBlocks::condition(const std::uint8_t tags) const
    {
      PointCondition result;
      if (tags & (bottom | top))
        {
          result.fixed[1] = true;
          if (tags & top)
            result.final_value[1] = top_displacement;
          result.fixed[0] = edges_held_in_x || (tags & left) != 0;
          if (edges_held_in_x && (tags & top))
            result.final_value[0] = top_displacement_x;
        }
      return result;
    }

    namespace
    {
      const SceneRegistration<ContactBlocks> registration(
        "contact blocks",
        "two stacked blocks in contact (subsection \"contact blocks\").");
    } // namespace
  }   // namespace solid
} // namespace surfin
