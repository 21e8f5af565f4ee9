// Bad input to the deposition program stops it before the first step with a
// message that names the file, the parameter and the problem, and a non-zero
// exit code (issue 13: unknown part index, Delta theta <= 0, a stream that
// starts inside the plate, negative emissivity, a stream the seed cannot
// resolve).
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "deposition_test_tools.h"

namespace
{
  void
  case_with(const std::string &title,
            const std::string &file,
            const std::string &content)
  {
    std::ofstream(file) << "subsection output\n  set directory = out\nend\n"
                        << content;
    std::cout << "--- " << title << std::endl;
    const int code = deposition_test::run_program({file});
    std::cout << "exit code " << code << std::endl;
  }
} // namespace

int
main()
{
  case_with("unknown part (point group) index",
            "group.prm",
            "subsection remeshing\n  subsection point adaptivity\n"
            "    set enable = true\n    set groups = 2, 3\n  end\nend\n");
  case_with("melt range Delta theta = 0",
            "range0.prm",
            "subsection material\n  set melt range = 0\nend\n");
  case_with("melt range Delta theta < 0",
            "range.prm",
            "subsection material\n  set melt range = -20\nend\n");
  case_with("stream starts inside the plate",
            "inside.prm",
            "subsection scene\n  subsection geometry\n"
            "    set initial gap = -0.1\n  end\nend\n");
  case_with("negative emissivity",
            "emissivity.prm",
            "subsection heat loss\n  subsection stream\n"
            "    set emissivity = -0.2\n  end\nend\n");
  case_with("stream too narrow for the seed",
            "seed.prm",
            "subsection scene\n  subsection geometry\n"
            "    set stream seed = 0.2\n  end\nend\n");
  case_with("stream too narrow for the seed (from the process)",
            "flow.prm",
            "subsection scene\n  subsection process\n"
            "    set mass flow rate = 1e-6\n  end\nend\n");
}
