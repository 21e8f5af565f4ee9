#include <surfin/base/input_error.h>
#include <surfin/solid/curve_seeding.h>
#include <surfin/solid/scene.h>

#include <cmath>
#include <sstream>

namespace surfin
{
  namespace solid
  {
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


    namespace
    {
      using remeshing::Point2;

      /// The asperity of height @p height and width @p width at the
      /// distance @p s from its centre: a cosine bump, 0 outside.
      double
      bump(const double s, const double height, const double width)
      {
        return std::abs(s) <= 0.5 * width
                 ? 0.5 * height * (1.0 + std::cos(2.0 * M_PI * s / width))
                 : 0.0;
      }

      /// @p n intervals that fit @p length with about the spacing @p h.
      unsigned int
      intervals(const double length, const double h)
      {
        return std::max(1.0, std::round(length / h));
      }
    } // namespace


    void
    AsperityPair::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.enter_subsection("asperity pair");
      prm.declare_entry("period",
                        "20",
                        Patterns::Double(),
                        "Width of the periodic cut-out (mm), the distance "
                        "of the side edges; > 0.");
      prm.declare_entry("substrate height",
                        "5",
                        Patterns::Double(),
                        "Height h_s of the substrate (body 0) below its "
                        "asperity (mm); > grading height.");
      prm.declare_entry("asperity height",
                        "2.5",
                        Patterns::Double(),
                        "Height A of both asperities (mm); > 0.");
      prm.declare_entry("asperity width",
                        "10",
                        Patterns::Double(),
                        "Base width w of both asperities (mm); each "
                        "asperity must lie inside the period.");
      prm.declare_entry("substrate asperity x",
                        "12.5",
                        Patterns::Double(),
                        "Centre of the substrate's asperity (mm).");
      prm.declare_entry("counter asperity x",
                        "8.5",
                        Patterns::Double(),
                        "Centre of the counter body's asperity (mm), left "
                        "of the substrate's: the top moves to the right.");
      prm.declare_entry("interference",
                        "1.25",
                        Patterns::Double(),
                        "How far the counter body's tip reaches below the "
                        "substrate asperity's crest (mm), in [0, A): the "
                        "height of the part that is sheared off.");
      prm.declare_entry("upper thickness",
                        "7.5",
                        Patterns::Double(),
                        "Thickness of the counter body (body 1) above its "
                        "asperity (mm); > seed size.");
      prm.declare_entry("seed size",
                        "0.5",
                        Patterns::Double(),
                        "Point spacing l_seed (mm); > 0.");
      prm.declare_entry("substrate edge seed size",
                        "2",
                        Patterns::Double(),
                        "Point spacing at the substrate's bottom (mm), "
                        "reached linearly from the seed size at the "
                        "grading height; >= seed size.");
      prm.declare_entry("grading height",
                        "3",
                        Patterns::Double(0),
                        "Height (mm) below which the substrate's spacing "
                        "grows to the edge seed size (0: none).");
      prm.declare_entry("top displacement",
                        "4",
                        Patterns::Double(),
                        "Displacement u_x of the counter body's top edge "
                        "(mm) at the end time, reached linearly (u_y = 0): "
                        "the velocity is this over the end time.");
      prm.leave_subsection();
    }


    void
    AsperityPair::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "asperity pair", [&]() {
        period                   = get_positive_double(prm, "period");
        substrate_height         = prm.get_double("substrate height");
        asperity_height          = get_positive_double(prm, "asperity height");
        asperity_width           = get_positive_double(prm, "asperity width");
        substrate_asperity_x     = prm.get_double("substrate asperity x");
        counter_asperity_x       = prm.get_double("counter asperity x");
        interference             = prm.get_double("interference");
        upper_thickness          = prm.get_double("upper thickness");
        seed_size                = get_positive_double(prm, "seed size");
        substrate_edge_seed_size = prm.get_double("substrate edge seed size");
        grading_height           = prm.get_double("grading height");
        top_displacement         = prm.get_double("top displacement");

        require_parameter(substrate_edge_seed_size >= seed_size,
                          "substrate edge seed size",
                          "must be >= the seed size");
        require_parameter(substrate_height > grading_height + seed_size,
                          "substrate height",
                          "must exceed the grading height by a seed size");
        require_parameter(upper_thickness > seed_size,
                          "upper thickness",
                          "must exceed the seed size");
        const auto inside_period = [&](const double centre) {
          return centre - 0.5 * asperity_width >= 0.0 &&
                 centre + 0.5 * asperity_width <= period;
        };
        // An asperity across a side edge would make the side edges differ.
        require_parameter(inside_period(substrate_asperity_x),
                          "substrate asperity x",
                          "must keep the asperity (x +- width / 2) inside "
                          "[0, period], so that the side edges are images");
        require_parameter(inside_period(counter_asperity_x),
                          "counter asperity x",
                          "must keep the asperity (x +- width / 2) inside "
                          "[0, period], so that the side edges are images");
        require_parameter(interference >= 0.0 && interference < asperity_height,
                          "interference",
                          "must lie in [0, asperity height)");
        for (unsigned int i = 0; i <= 1000; ++i)
          {
            const double x = period * i / 1000.0;
            if (!(counter_surface(x) > substrate_surface(x)))
              {
                std::ostringstream problem;
                problem << "puts the asperities into each other at x = " << x
                        << ": move them apart or reduce the interference";
                throw InputError("counter asperity x", problem.str());
              }
          }
      });
    }


    double
    AsperityPair::substrate_surface(const double x) const
    {
      return substrate_height +
             bump(x - substrate_asperity_x, asperity_height, asperity_width);
    }


    double
    AsperityPair::counter_surface(const double x) const
    {
      // The tip (the lowest point) the interference below the crest.
      const double flat =
        substrate_height + 2.0 * asperity_height - interference;
      return flat -
             bump(x - counter_asperity_x, asperity_height, asperity_width);
    }


    void
    AsperityPair::create_points(remeshing::PointCloud &cloud) const
    {
      cloud.resize(0);
      const double tol = 1e-9 * period;
      // A surface, its ends on the side edges.
      const auto add_surface = [&](const std::function<double(double)> &y,
                                   const unsigned int                   body) {
        auto points = sample_curve(
          [&](const double t) { return Point2(t * period, y(t * period)); },
          [&](const Point2 &) { return seed_size; });
        points.emplace_back(period, y(period));
        for (const Point2 &x : points)
          {
            const unsigned int p = cloud.add_point(
              x, x[0] < tol ? left : (x[0] > period - tol ? right : 0));
            cloud.group[p] = body;
          }
      };
      // A row of points at height @p y with about the spacing @p h, every
      // other row shifted by half a spacing (with the end points added);
      // both ends lie on the side edges, so that the sides are images.
      const auto add_row = [&](const double                       y,
                               const double                       h,
                               const bool                         shifted,
                               const std::uint8_t                 row_tags,
                               const unsigned int                 body,
                               const std::function<bool(double)> &inside) {
        const std::vector<double> xs =
          row_positions(period, intervals(period, h), shifted);
        for (const double x : xs)
          if (row_tags != 0 || inside(x))
            {
              std::uint8_t tags = row_tags;
              if (x < tol)
                tags |= left | (row_tags & top ? monitor : 0);
              if (x > period - tol)
                tags |= right;
              const unsigned int p = cloud.add_point(Point2(x, y), tags);
              cloud.group[p]       = body;
            }
      };

      // The substrate: graded rows up to the grading height, then rows of
      // the seed size that hit its flat surface, and the surface itself.
      std::vector<double> levels = {0.0};
      if (grading_height > 0.0)
        {
          const unsigned int n =
            intervals(grading_height,
                      0.5 * (seed_size + substrate_edge_seed_size));
          std::vector<double> spacing(n);
          double              sum = 0.0;
          for (unsigned int k = 0; k < n; ++k)
            {
              spacing[k] =
                substrate_edge_seed_size +
                (seed_size - substrate_edge_seed_size) * (k + 0.5) / n;
              sum += spacing[k];
            }
          for (unsigned int k = 0; k < n; ++k)
            levels.push_back(levels.back() + spacing[k] * grading_height / sum);
        }
      const double fine_spacing =
        (substrate_height - grading_height) /
        intervals(substrate_height - grading_height, seed_size);
      while (levels.back() + fine_spacing < substrate_height + asperity_height)
        levels.push_back(levels.back() + fine_spacing);
      for (unsigned int j = 0; j < levels.size(); ++j)
        {
          const double y = levels[j];
          const double h =
            y >= grading_height
              ? seed_size
              : substrate_edge_seed_size +
                  (seed_size - substrate_edge_seed_size) * y / grading_height;
          // Off the surface by more than half a seed (vertically: 0.6 keeps
          // about half a seed normal to the asperity's flanks).
          add_row(y, h, j % 2 == 1, j == 0 ? bottom : 0, 0, [&](double x) {
            return y < substrate_surface(x) - 0.6 * seed_size;
          });
        }
      add_surface([&](const double x) { return substrate_surface(x); }, 0);

      // The counter body: rows of the seed size from its top edge down to
      // its tip, and its surface.
      const double flat  = counter_surface(0.0);
      const double top_y = flat + upper_thickness;
      const double upper_spacing =
        upper_thickness / intervals(upper_thickness, seed_size);
      for (unsigned int k = 0;
           top_y - k * upper_spacing > flat - asperity_height + 0.6 * seed_size;
           ++k)
        {
          const double y = top_y - k * upper_spacing;
          add_row(y, seed_size, k % 2 == 1, k == 0 ? top : 0, 1, [&](double x) {
            return y > counter_surface(x) + 0.6 * seed_size;
          });
        }
      add_surface([&](const double x) { return counter_surface(x); }, 1);
    }


    PointCondition
    AsperityPair::condition(const std::uint8_t tags) const
    {
      PointCondition result;
      if (tags & bottom)
        result.fixed = {{true, true}};
      if (tags & top)
        {
          result.fixed          = {{true, true}};
          result.final_value[0] = top_displacement;
        }
      return result;
    }

    namespace
    {
      const SceneRegistration<AsperityPair>
        registration("asperity pair",
                     "two periodic surfaces with one asperity each, sheared "
                     "off against each other (subsection \"asperity pair\").");
    } // namespace
  }   // namespace solid
} // namespace surfin
