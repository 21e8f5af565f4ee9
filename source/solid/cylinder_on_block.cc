#include <surfin/base/input_error.h>
#include <surfin/solid/scene.h>

#include <cmath>
#include <functional>

namespace surfin
{
  namespace solid
  {
    namespace
    {
      using remeshing::Point2;

      /**
       * Points on the curve @p curve (parameter 0 ... 1) with the local
       * spacing @p spacing: from the start, without the end point (the start
       * of the next curve); the count is the rounded integral of ds / h.
       */
      std::vector<Point2>
      sample_curve(const std::function<Point2(double)>         &curve,
                   const std::function<double(const Point2 &)> &spacing)
      {
        constexpr unsigned int fine = 4000;
        std::vector<double>    count(fine + 1, 0.0);
        for (unsigned int i = 0; i < fine; ++i)
          {
            const Point2 a = curve(double(i) / fine),
                         b = curve(double(i + 1) / fine);
            count[i + 1] =
              count[i] + (b - a).norm() / spacing(a + 0.5 * (b - a));
          }
        const unsigned int  n = std::max(1.0, std::round(count[fine]));
        std::vector<Point2> points;
        unsigned int        i = 0;
        for (unsigned int k = 0; k < n; ++k)
          {
            const double target = count[fine] * k / n;
            while (count[i + 1] < target)
              ++i;
            const double t =
              (target - count[i]) / std::max(count[i + 1] - count[i], 1e-300);
            points.push_back(curve((i + t) / fine));
          }
        return points;
      }
    } // namespace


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
        radius           = prm.get_double("radius");
        half_width       = prm.get_double("half width");
        height           = prm.get_double("height");
        contact_spacing  = prm.get_double("contact spacing");
        growth           = prm.get_double("growth");
        top_displacement = prm.get_double("top displacement");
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

      for (unsigned int b = 0; b < 2; ++b)
        {
          // The boundary, counter-clockwise from the first contact point.
          std::vector<std::function<Point2(double)>> curves;
          if (b == 0)
            curves = {[&](double t) { return Point2(0.0, -H * t); },
                      [&](double t) { return Point2(W * t, -H); },
                      [&](double t) { return Point2(W, -H * (1.0 - t)); },
                      [&](double t) { return Point2(W * (1.0 - t), 0.0); }};
          else
            curves = {[&](double t) {
                        // From the lowest point (exactly the origin).
                        const double angle = 0.5 * M_PI * t;
                        return Point2(R * std::sin(angle),
                                      R - R * std::cos(angle));
                      },
                      [&](double t) { return Point2(R * (1.0 - t), R); },
                      [&](double t) { return Point2(0.0, R * (1.0 - t)); }};
          std::vector<Point2> points;
          for (const auto &curve : curves)
            for (const Point2 &p : sample_curve(curve, spacing))
              points.push_back(p);

          // Rings around the first contact point, at least half a spacing
          // away from the boundary.
          const auto distance_to_boundary = [&](const Point2 &p) {
            if (b == 0)
              return std::min({p[0], -p[1], W - p[0], H + p[1]});
            return std::min({p[0], R - p[1], R - (p - centre).norm()});
          };
          const double r_max =
            b == 0 ? std::sqrt(W * W + H * H) : std::sqrt(2.0) * R;
          for (double r = contact_spacing; r < r_max;
               r += spacing(Point2(r, 0.0)))
            {
              const double       h = spacing(Point2(r, 0.0));
              const unsigned int n =
                std::max(1.0, std::round(0.5 * M_PI * r / h));
              for (unsigned int k = 0; k < n; ++k)
                {
                  const double angle =
                    (b == 0 ? -0.5 * M_PI : 0.0) + 0.5 * M_PI * (k + 0.5) / n;
                  const Point2 p(r * std::cos(angle), r * std::sin(angle));
                  if (distance_to_boundary(p) >= 0.5 * h)
                    points.push_back(p);
                }
            }

          for (const Point2 &p : points)
            {
              std::uint8_t tags = 0;
              if (p[0] < tol)
                tags |= left;
              if (b == 0 && p[1] < -H + tol)
                tags |= bottom;
              if (b == 0 && p[0] > W - tol)
                tags |= right;
              if (b == 1 && p[1] > R - tol)
                tags |= top | (p[0] < tol ? monitor : 0);
              const unsigned int i = cloud.add_point(p, tags);
              cloud.group[i]       = b;
            }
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
        }
      return result;
    }
  } // namespace solid
} // namespace surfin
