// Bad input stops the application before the first step with a message that
// names the file, the parameter and the problem, and a non-zero exit code.
#include "solid_test_tools.h"

#include <fstream>
#include <iostream>
#include <vector>

namespace
{
  void
  case_with(const std::string       &title,
            const std::string       &file,
            const std::string       &content,
            std::vector<std::string> extra = {})
  {
    std::ofstream(file) << content;
    std::cout << "--- " << title << std::endl;
    extra.insert(extra.begin(), file);
    const int code = test_tools::run_application(extra, nullptr, false);
    std::cout << "exit code " << code << std::endl;
  }
} // namespace

int
main()
{
  const std::string base = "subsection output\n  set directory = out\nend\n";
  case_with("unknown parameter",
            "unknown.prm",
            base + "subsection material\n  set poisson ratio = 0.3\nend\n");
  case_with("value out of range",
            "alpha.prm",
            base + "subsection remeshing\n  set alpha = -1\nend\n");
  case_with("alpha = 0",
            "alpha0.prm",
            base + "subsection remeshing\n  set alpha = 0\nend\n");
  case_with("stabilisation factor given for TRI6",
            "tri6.prm",
            base + "subsection discretisation\n  set element = TRI6\n"
                   "  set stabilisation factor = 100\nend\n");
  case_with("output folder that cannot be created",
            "folder.prm",
            "subsection output\n  set directory = /proc/surfin/out\nend\n");
  case_with("override with a bad value",
            "override.prm",
            base,
            {"--set", "geometry/columns=0"});
  case_with("inconsistent time steps",
            "time.prm",
            base + "subsection time\n  set output interval = 2\n"
                   "  set initial time step = 5\nend\n");
  case_with("negative modulus",
            "modulus.prm",
            base + "subsection material\n  set shear modulus = -2\nend\n");
  case_with("zero bulk modulus",
            "bulk.prm",
            base + "subsection material\n  set bulk modulus = 0\nend\n");
  case_with("yield stress <= 0",
            "yield.prm",
            base + "subsection material\n  set model = J2 plasticity\n"
                   "  subsection hardening\n    set initial yield stress = 0\n"
                   "  end\nend\n");
  case_with("Swift law with zero initial yield stress",
            "swift.prm",
            base + "subsection material\n  set model = J2 plasticity\n"
                   "  subsection hardening\n    set law = Swift\n"
                   "    set Swift strain offset = 0\n  end\nend\n");
  case_with("softening",
            "softening.prm",
            base + "subsection material\n  set model = J2 plasticity\n"
                   "  subsection hardening\n    set hardening modulus = -1\n"
                   "  end\nend\n");
  case_with("elastic energy given for a hyperelastic material",
            "energy.prm",
            base + "subsection material\n  set elastic energy = (3.24)\nend\n");
  case_with("alpha_ins breakpoints out of order",
            "breakpoints.prm",
            base + "subsection point adaptivity\n"
                   "  set alpha_ins plastic strains = 1, 0.2\nend\n");
  case_with("empty adaptivity region",
            "region.prm",
            base + "subsection point adaptivity\n"
                   "  set region y range = 3, 3\nend\n");
  case_with("cut-out bounds that are no numbers",
            "cut_out.prm",
            base + "subsection remeshing\n"
                   "  set cut-out x range = 0, 20 mm\nend\n");
  case_with("point adaptivity without remeshing",
            "adaptivity_fem.prm",
            base + "subsection discretisation\n  set method = FEM\nend\n"
                   "subsection point adaptivity\n  set enable = true\nend\n");
  case_with("resume without a restart file",
            "resume.prm",
            "subsection output\n  set directory = empty\nend\n"
            "subsection restart\n  set resume = true\nend\n");
  const std::string contact_blocks =
    base + "subsection scene\n  set type = contact blocks\nend\n"
           "subsection contact blocks\n  set lower columns = 2\n"
           "  set lower rows = 2\n  set upper columns = 3\n"
           "  set upper rows = 3\nend\n";
  case_with("bodies that overlap at the start",
            "overlap.prm",
            contact_blocks + "subsection contact blocks\n"
                             "  set initial gap = -0.2\nend\n"
                             "subsection contact\n  set enable = true\nend\n");
  case_with("alpha_stab = 0",
            "alpha_stab_zero.prm",
            contact_blocks + "subsection contact\n  set enable = true\n"
                             "  set alpha stab = 0\nend\n");
  case_with("negative alpha_stab",
            "alpha_stab_negative.prm",
            contact_blocks + "subsection contact\n  set enable = true\n"
                             "  set alpha stab = -0.01\nend\n");
  case_with("contact with TRI6 FEM",
            "contact_tri6.prm",
            contact_blocks + "subsection contact\n  set enable = true\nend\n"
                             "subsection discretisation\n"
                             "  set element = TRI6\n  set method = FEM\nend\n");
  case_with("material separation with FEM",
            "separation_fem.prm",
            base + "subsection discretisation\n  set method = FEM\nend\n"
                   "subsection remeshing\n  subsection material separation\n"
                   "    set enable = true\n  end\nend\n");
  case_with("separation breakpoints out of order",
            "separation_order.prm",
            base + "subsection remeshing\n  subsection material separation\n"
                   "    set enable = true\n    set onset strain = 2\n"
                   "    set failure strain = 1\n  end\nend\n");
  case_with("notch too narrow for the alpha shape",
            "notch.prm",
            base + "subsection geometry\n  set notch depth = 0.5\n"
                   "  set notch height = 0.1\nend\n");
  case_with("periodic side edges that are no images",
            "periodic.prm",
            base + "subsection geometry\n  set notch depth = 0.5\n"
                   "  set notch height = 0.8\nend\n"
                   "subsection boundary conditions\n  set left = none\n"
                   "  set right = none\n  set periodic sides = true\nend\n");
  std::cout << "--- missing file" << std::endl;
  const int missing =
    test_tools::run_application({"no_such_file.prm"}, nullptr, false);
  std::cout << "exit code " << missing << std::endl;
  std::cout << "--- good input" << std::endl;
  std::ofstream("good.prm") << base;
  const int good = test_tools::run_application({"good.prm"}, nullptr, false);
  std::cout << "exit code " << good << std::endl;
  return 0;
}
