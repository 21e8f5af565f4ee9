#include <surfin/base/input_error.h>
#include <surfin/solid/scene.h>

namespace surfin
{
  namespace solid
  {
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

    namespace
    {
      const SceneRegistration<CooksMembrane>
        registration("Cook's membrane",
                     "section 4.5.1 (subsection \"Cook's membrane\").");
    } // namespace
  }   // namespace solid
} // namespace surfin
