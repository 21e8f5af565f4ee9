// Bad input of wear_runover stops it before the first increment with a
// message that names the file, the parameter and the problem: a sliding angle
// outside [0, 90] (and other than 0 in 2d), a load that never closes the
// contact, fewer than 4 elements per wavelength, a negative wear
// coefficient, a friction factor outside [0, 1]; for the honeycomb (issue
// 15) a pitch smaller than the dimples allow, a dimple deeper than the
// cutter's radius, edges rounded so far that the dimples flatten, a sliding
// angle other than 0 and 30 and a 2d run.
#include <surfin/base/application.h>
#include <surfin/wear/wear_runover.h>

#include <fstream>
#include <iostream>
#include <vector>

namespace
{
  void
  case_with(const std::string &title,
            const std::string &file,
            const std::string &content)
  {
    std::ofstream(file) << content;
    std::cout << "--- " << title << std::endl;
    std::vector<std::string> arguments = {"wear_runover", file};
    std::vector<char *>      argv;
    for (auto &a : arguments)
      argv.push_back(a.data());
    const int code = surfin::run_application(
      argv.size(),
      argv.data(),
      "wear_runover",
      [](dealii::ParameterHandler &prm) {
        surfin::wear::WearRunover<2>::declare_parameters(prm);
      },
      [](dealii::ParameterHandler &prm) {
        if (prm.get_integer("dimension") == 2)
          surfin::wear::WearRunover<2> runover(prm);
        else
          surfin::wear::WearRunover<3> runover(prm);
        std::cout << "(the run would start here)" << std::endl;
      });
    std::cout << "exit code " << code << std::endl;
  }
} // namespace

int
main()
{
  const std::string base = "subsection output\n  set directory = out\nend\n";
  case_with(
    "sliding angle above 90",
    "angle.prm",
    base +
      "set dimension = 3\nsubsection tool\n  set sliding angle = 95\nend\n");
  case_with("sliding angle other than 0 in 2d",
            "angle2d.prm",
            base + "subsection tool\n  set sliding angle = 45\nend\n");
  case_with("a load that never closes the contact",
            "load.prm",
            base + "subsection load\n  set contact pressure = 0\nend\n");
  case_with("closing displacement upwards",
            "closing.prm",
            base +
              "subsection load\n  set closing displacement = -1e-4\nend\n");
  case_with("fewer than 4 elements per wavelength",
            "elements.prm",
            base + "subsection sheet\n  set element size = 0.08\nend\n");
  case_with("negative wear coefficient",
            "wear.prm",
            base + "subsection wear\n  set coefficient = -1e-9\nend\n");
  case_with("friction factor above 1",
            "factor.prm",
            base + "subsection contact\n  set law = combined\n  set friction "
                   "factor = 1.5\nend\n");
  case_with("negative rezoning strain",
            "rezoning.prm",
            base + "subsection sheet\n  set rezoning strain = -0.5\nend\n");
  const std::string honeycomb =
    base + "set dimension = 3\nsubsection tool\n  set shape = honeycomb\n";
  case_with("a honeycomb pitch smaller than the dimples allow",
            "pitch.prm",
            honeycomb +
              "  subsection honeycomb\n    set pitch = 0.07\n  end\nend\n");
  case_with(
    "a dimple deeper than the cutter's radius",
    "depth.prm",
    honeycomb +
      "  subsection honeycomb\n    set dimple depth = 0.2\n  end\nend\n");
  case_with(
    "honeycomb edges rounded so far that the dimples flatten",
    "edge_radius.prm",
    honeycomb +
      "  subsection honeycomb\n    set edge radius = 0.05\n  end\nend\n");
  case_with("a honeycomb at a sliding angle other than 0 and 30",
            "honeycomb_angle.prm",
            honeycomb + "  set sliding angle = 45\nend\n");
  case_with("a honeycomb in 2d",
            "honeycomb_2d.prm",
            base + "subsection tool\n  set shape = honeycomb\nend\n");
  case_with("a valid scene", "valid.prm", base);
  case_with("a valid honeycomb scene",
            "valid_honeycomb.prm",
            honeycomb +
              "end\nsubsection sheet\n  set element size = 0.025\nend\n");
}
