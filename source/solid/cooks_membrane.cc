#include <surfin/base/input_error.h>
#include <surfin/solid/scene.h>

namespace surfin
{
  namespace solid
  {
    void
    CooksMembrane::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Cook's membrane");
      prm.declare_entry("elements per side",
                        "16",
                        dealii::Patterns::Integer(1),
                        "n: the seed grid has (n + 1)^2 points, n edges on "
                        "every side of the membrane.");
      prm.declare_entry("total load",
                        "1",
                        dealii::Patterns::Double(),
                        "Vertical force on the right edge at the end time, "
                        "per unit thickness (N/mm), a dead load rising "
                        "linearly with time.");
      prm.leave_subsection();
    }


    void
    CooksMembrane::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "Cook's membrane", [&]() {
        elements_per_side = prm.get_integer("elements per side");
        total_load        = prm.get_double("total load");
      });
    }


    void
    CooksMembrane::create_points(remeshing::PointCloud &cloud) const
    {
      // Corners of the bilinear map (xi, eta) in [0, 1]^2 -> membrane.
      const remeshing::Point2 corners[4] = {{0.0, 0.0},
                                            {48.0, 44.0},
                                            {0.0, 44.0},
                                            {48.0, 60.0}};
      const unsigned int      n          = elements_per_side;
      cloud.resize(0);
      for (unsigned int j = 0; j <= n; ++j)
        for (unsigned int i = 0; i <= n; ++i)
          {
            const double            xi = double(i) / n, eta = double(j) / n;
            const remeshing::Point2 x =
              (1 - xi) * (1 - eta) * corners[0] + xi * (1 - eta) * corners[1] +
              (1 - xi) * eta * corners[2] + xi * eta * corners[3];
            std::uint8_t tags = 0;
            if (i == 0)
              tags |= left;
            if (i == n)
              tags |= right;
            if (j == 0)
              tags |= bottom;
            if (j == n)
              tags |= top;
            if (i == n && j == n)
              tags |= monitor;
            const unsigned int p = cloud.add_point(x, tags);
            if (i == n)
              cloud.reference_nodal_force[p][1] =
                (j == 0 || j == n ? 0.5 : 1.0) * total_load / n;
          }
    }


    PointCondition
    CooksMembrane::condition(const std::uint8_t tags) const
    {
      PointCondition result;
      if (tags & left)
        result.fixed = {{true, true}};
      return result;
    }
  } // namespace solid
} // namespace surfin
