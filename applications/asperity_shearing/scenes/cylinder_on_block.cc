#include <surfin/base/input_error.h>
#include <surfin/solid/curve_seeding.h>
#include <surfin/solid/scene.h>

#include <cmath>
#include <functional>

namespace surfin
{
  namespace solid
  {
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


    using remeshing::Point2;


    void
    CylinderOnBlock::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.enter_subsection("cylinder on block");
      prm.declare_entry("radius", "50", Patterns::Double(), "R (mm), > 0.");
      prm.declare_entry("half width",
                        "100",
                        Patterns::Double(),
                        "Half the block's width (mm), the model's extent "
                        "in x; > radius.");
      prm.declare_entry("height",
                        "200",
                        Patterns::Double(),
                        "Block height (mm).");
      prm.declare_entry("contact spacing",
                        "0.25",
                        Patterns::Double(),
                        "Point spacing h_0 at the first contact point (mm).");
      prm.declare_entry("growth",
                        "0.03",
                        Patterns::Double(0),
                        "Growth g of the spacing h = h_0 + g r with the "
                        "distance r from the first contact point.");
      prm.declare_entry("full model",
                        "false",
                        Patterns::Bool(),
                        "The whole roller instead of the half model with "
                        "the symmetry line x = 0 (needed for tangential "
                        "loads).");
      prm.declare_entry("tangential displacement",
                        "0",
                        Patterns::Double(),
                        "Full model: final u_x of the cylinder's top edge "
                        "(mm), applied after the normal one.");
      prm.declare_entry("normal stage",
                        "1",
                        Patterns::Double(),
                        "Fraction of the end time over which the top "
                        "displacement ramps up; the tangential one ramps up "
                        "over the rest. In (0, 1].");
      prm.declare_entry("top displacement",
                        "-1.55",
                        Patterns::Double(),
                        "Final u_y of the cylinder's top edge (mm), reached "
                        "at the end time (linear ramp).");
      prm.leave_subsection();
    }


    void
    CylinderOnBlock::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "cylinder on block", [&]() {
        radius                  = prm.get_double("radius");
        half_width              = prm.get_double("half width");
        height                  = prm.get_double("height");
        contact_spacing         = prm.get_double("contact spacing");
        growth                  = prm.get_double("growth");
        top_displacement        = prm.get_double("top displacement");
        full_model              = prm.get_bool("full model");
        tangential_displacement = prm.get_double("tangential displacement");
        normal_stage            = prm.get_double("normal stage");
        require_parameter(normal_stage > 0 && normal_stage <= 1,
                          "normal stage",
                          "must lie in (0, 1]");
        require_parameter(full_model || tangential_displacement == 0.0,
                          "tangential displacement",
                          "is given, but the half model has the symmetry "
                          "line x = 0 (set full model = true)");
        require_parameter(normal_stage < 1 || tangential_displacement == 0.0,
                          "normal stage",
                          "= 1 leaves no time for the tangential "
                          "displacement");
        require_parameter(radius > 0, "radius", "must be > 0");
        require_parameter(half_width > radius,
                          "half width",
                          "must be larger than the radius");
        require_parameter(height > 0, "height", "must be > 0");
        require_parameter(contact_spacing > 0 && contact_spacing < 0.1 * radius,
                          "contact spacing",
                          "must lie in (0, radius / 10)");
      });
    }


    void
    CylinderOnBlock::create_points(remeshing::PointCloud &cloud) const
    {
      const auto spacing = [&](const Point2 &p) {
        return contact_spacing + growth * p.norm();
      };
      const double R = radius, W = half_width, H = height;
      const Point2 centre(0.0, R);
      cloud.resize(0);
      const double tol = 1e-9 * R;

      const bool full = full_model;
      for (unsigned int b = 0; b < 2; ++b)
        {
          // The boundary, counter-clockwise, through the first contact
          // point.
          std::vector<std::function<Point2(double)>> curves;
          const auto arc = [&](const double from, const double to) {
            return [&, from, to](double t) {
              // Angles from the lowest point (exactly the origin).
              const double angle = from + (to - from) * t;
              return Point2(R * std::sin(angle), R - R * std::cos(angle));
            };
          };
          if (b == 0 && !full)
            curves = {[&](double t) { return Point2(0.0, -H * t); },
                      [&](double t) { return Point2(W * t, -H); },
                      [&](double t) { return Point2(W, -H * (1.0 - t)); },
                      [&](double t) { return Point2(W * (1.0 - t), 0.0); }};
          else if (b == 0)
            curves = {[&](double t) { return Point2(-W, -H * t); },
                      [&](double t) { return Point2(-W + 2.0 * W * t, -H); },
                      [&](double t) { return Point2(W, -H * (1.0 - t)); },
                      [&](double t) { return Point2(W * (1.0 - t), 0.0); },
                      [&](double t) { return Point2(-W * t, 0.0); }};
          else if (!full)
            curves = {arc(0.0, 0.5 * M_PI),
                      [&](double t) { return Point2(R * (1.0 - t), R); },
                      [&](double t) { return Point2(0.0, R * (1.0 - t)); }};
          else
            curves = {arc(0.0, 0.5 * M_PI),
                      [&](double t) { return Point2(R * (1.0 - 2.0 * t), R); },
                      arc(-0.5 * M_PI, 0.0)};
          std::vector<Point2> points;
          for (const auto &curve : curves)
            for (const Point2 &p : sample_curve(curve, spacing))
              points.push_back(p);

          // Rings around the first contact point, at least half a spacing
          // away from the boundary.
          const auto distance_to_boundary = [&](const Point2 &p) {
            const double side =
              full ? W - std::abs(p[0]) : std::min(p[0], W - p[0]);
            if (b == 0)
              return std::min({side, -p[1], H + p[1]});
            return std::min(
              {full ? R : p[0], R - p[1], R - (p - centre).norm()});
          };
          const double r_max =
            b == 0 ? std::sqrt(W * W + H * H) : std::sqrt(2.0) * R;
          const double span  = full ? M_PI : 0.5 * M_PI;
          const double start = b == 0 ? -span : 0.0;
          for (double r = contact_spacing; r < r_max;
               r += spacing(Point2(r, 0.0)))
            {
              const double       h = spacing(Point2(r, 0.0));
              const unsigned int n = std::max(1.0, std::round(span * r / h));
              for (unsigned int k = 0; k < n; ++k)
                {
                  const double angle = start + span * (k + 0.5) / n;
                  const Point2 p(r * std::cos(angle), r * std::sin(angle));
                  if (distance_to_boundary(p) >= 0.5 * h)
                    points.push_back(p);
                }
            }

          unsigned int middle_of_top = dealii::numbers::invalid_unsigned_int;
          for (const Point2 &p : points)
            {
              std::uint8_t tags = 0;
              if (!full && p[0] < tol)
                tags |= left;
              if (b == 0 && p[1] < -H + tol)
                tags |= bottom;
              if (b == 0 && p[0] > W - tol)
                tags |= right;
              if (b == 1 && p[1] > R - tol)
                tags |= top;
              const unsigned int i = cloud.add_point(p, tags);
              cloud.group[i]       = b;
              if ((tags & top) &&
                  (middle_of_top == dealii::numbers::invalid_unsigned_int ||
                   std::abs(p[0]) < std::abs(cloud.X[middle_of_top][0])))
                middle_of_top = i;
            }
          if (b == 1)
            cloud.boundary_tags[middle_of_top] |= monitor;
        }
    }


    PointCondition
    CylinderOnBlock::condition(const std::uint8_t tags) const
    {
      PointCondition result;
      if (tags & left)
        result.fixed[0] = true;
      if (tags & bottom)
        result.fixed = {{true, true}};
      if (tags & top)
        {
          result.fixed[1]       = true;
          result.final_value[1] = top_displacement;
          result.ramp[1]        = {{0.0, normal_stage}};
          if (full_model)
            {
              // Held in x while it moves down, then moved sideways.
              result.fixed[0]       = true;
              result.final_value[0] = tangential_displacement;
              result.ramp[0]        = {{normal_stage, 1.0}};
            }
        }
      return result;
    }

    namespace
    {
      const SceneRegistration<CylinderOnBlock>
        registration("cylinder on block",
                     "a half cylinder pressed onto a block (subsection "
                     "\"cylinder on block\").");
    } // namespace
  }   // namespace solid
} // namespace surfin
