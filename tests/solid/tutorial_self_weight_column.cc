// The worked example of doc/extending.md, "Adding a scene": a scene written
// outside the library, registered by name and run by the PFEM solid.
//
// A column of width W and height H stands on a fixed floor and carries its
// own weight, rho_0 g per unit volume; nu = 0, so that the stress is
// uniaxial and the column stays a rectangle. Equilibrium gives the floor's
// reaction rho_0 g W H exactly; for small strains the top sinks by
//   u_top = rho_0 g H^2 / (2 E)
// (a bar under its own weight, e.g. Timoshenko & Goodier, Theory of
// Elasticity, section 100; here rho_0 g H / E = 1e-4, so that finite
// strain changes it by about 1e-4). The linear triangles cannot hold the
// quadratic u_y(y) exactly: measured, TRI3 is 1.3 % off with 4 cells across
// and 0.39 % with 8, P1P1 0.91 % and 0.26 % (second order). Checked: the
// reaction to 1e-6, u_top within 1.5 % with 4 cells across and its error at
// least 3 times smaller with 8, with TRI3 and P1P1, in FEM and PFEM mode.
#include "solid_test_tools.h"

#include <surfin/solid/scene.h>

#include <array>
#include <fstream>
#include <iomanip>

namespace
{
  using namespace surfin;

  // 1. The scene: its parameters, its points with boundary tags, the
  //    Dirichlet conditions of the tags, and which tags are reported.
  class SelfWeightColumn : public solid::Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("self-weight column");
      prm.declare_entry("width",
                        "1",
                        dealii::Patterns::Double(0),
                        "Width W of the column (mm).");
      prm.declare_entry("height",
                        "4",
                        dealii::Patterns::Double(0),
                        "Height H of the column (mm).");
      prm.declare_entry("cells across",
                        "4",
                        dealii::Patterns::Integer(1),
                        "Cells across the width; the seed spacing is W / "
                        "this in both directions.");
      prm.leave_subsection();
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      prm.enter_subsection("self-weight column");
      width        = prm.get_double("width");
      height       = prm.get_double("height");
      cells_across = prm.get_integer("cells across");
      prm.leave_subsection();
    }

    void
    create_points(remeshing::PointCloud &cloud) const override
    {
      const double       h    = width / cells_across;
      const unsigned int rows = std::lround(height / h);
      for (unsigned int j = 0; j <= rows; ++j)
        for (unsigned int i = 0; i <= cells_across; ++i)
          {
            std::uint8_t tags = 0;
            if (j == 0)
              tags |= bottom;
            if (i == 0)
              tags |= left;
            if (j == rows && i == 0)
              tags |= monitor;
            cloud.add_point({i * h, j * h}, tags);
          }
    }

    solid::PointCondition
    condition(const std::uint8_t tags) const override
    {
      solid::PointCondition result;
      // The floor holds the column in y, its left corner also in x.
      if (tags & bottom)
        result.fixed = {{(tags & left) != 0, true}};
      return result;
    }

    std::uint8_t
    reaction_tag() const override
    {
      return bottom;
    }

    std::uint8_t
    monitor_tag() const override
    {
      return monitor;
    }

  private:
    double       width        = 1.0;
    double       height       = 4.0;
    unsigned int cells_across = 4;
  };

  // 2. The registration: from now on "scene/type = self-weight column"
  //    chooses it. In an application this line sits at the end of the
  //    scene's file in applications/<application>/scenes/.
  const solid::SceneRegistration<SelfWeightColumn>
    registration("self-weight column",
                 "a column under its own weight (subsection "
                 "\"self-weight column\"; doc/extending.md).");

  // 3. The parameter file of a run.
  const char *const parameter_file = R"(
subsection scene
  set type = self-weight column
end
subsection self-weight column
  set width        = 1
  set height       = 4
  set cells across = 4
end
subsection material
  # E = 2 G (1 + nu) = 1000 MPa with nu = 0 (K = 2 G / 3).
  set shear modulus = 500
  set bulk modulus  = 333.3333333333333
  set density       = 0.0025
end
subsection loads
  # rho_0 g H / E = 0.0025 * 10 * 4 / 1000 = 1e-4.
  set body force = 0, -10
end
subsection time
  set end time          = 1
  set output interval   = 1
  set initial time step = 1
end
)";
} // namespace


int
main()
{
  {
    std::ofstream file("self_weight_column.prm");
    file << parameter_file;
  }
  const double E = 1000.0, rho = 0.0025, g = 10.0, W = 1.0, H = 4.0;
  const double weight = rho * g * W * H;
  const double u_top  = -rho * g * H * H / (2.0 * E);
  std::cout << std::setprecision(6) << "weight " << weight
            << ", top displacement " << u_top << std::endl;
  for (const std::string element : {"TRI3", "P1P1"})
    for (const std::string method : {"FEM", "PFEM"})
      {
        // The column with 4 and with 8 cells across.
        std::array<double, 2> error;
        bool                  balanced = true, completed = true;
        for (unsigned int refinement = 0; refinement < 2; ++refinement)
          {
            const auto summary =
              test_tools::run_scene("self_weight_column.prm",
                                    {"self-weight column/cells across=" +
                                       std::to_string(4 << refinement),
                                     "discretisation/element=" + element,
                                     "discretisation/method=" + method,
                                     "output/directory=results",
                                     "output/vtu every=0"});
            completed = completed && summary.completed;
            balanced =
              balanced &&
              std::abs(std::abs(summary.final_reaction_force) / weight - 1.0) <
                1e-6;
            error[refinement] =
              std::abs(summary.final_monitor_uy / u_top - 1.0);
          }
        std::cout << element << " " << method << ": completed "
                  << (completed ? "yes" : "no")
                  << ", reaction = weight to 1e-6: "
                  << (balanced ? "yes" : "no")
                  << ", top displacement within 1.5 % with 4 cells across: "
                  << (error[0] < 0.015 ? "yes" : "no")
                  << ", its error at least 3 times smaller with 8: "
                  << (error[1] < error[0] / 3.0 ? "yes" : "no") << std::endl;
      }
}
