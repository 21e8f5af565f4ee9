// Restart between passovers: two passovers of the flat-tool runover in one
// run, against one passover, a stop, and a resumed run from restart.bin for
// the second. The resumed run must repeat the uninterrupted one bit for bit
// (wear history, the worn tool and the restart file).
#include "../file_tools.h"
#include "wear_test_tools.h"

#include <fstream>
#include <string>

using namespace surfin;

void
run(const std::string &directory, const std::string &extra)
{
  dealii::ParameterHandler prm;
  wear_test::parameters(prm,
                        "flat",
                        0.02,
                        directory,
                        "subsection wear\n set max passovers = 2\nend\n" +
                          extra);
  wear::WearRunover<2> runover(prm);
  runover.run();
}

int
main()
{
  run("uninterrupted", "");
  run("resumed", "subsection restart\n set stop after passovers = 1\nend\n");
  run("resumed", "subsection restart\n set resume = true\nend\n");
  std::ofstream out("output");
  for (const std::string file :
       {"wear_history.csv", "tool-0002.csv", "restart.bin"})
    out << file << " of the resumed run equals the uninterrupted one's: "
        << (test_tools::same_file_content("uninterrupted/" + file,
                                          "resumed/" + file)
              ? "yes"
              : "no")
        << '\n';
}
