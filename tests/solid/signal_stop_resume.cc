// A run stopped by SIGTERM finishes the step it is in, writes its restart
// file (with the solver history: the reused LU factors and rates) and
// summary.json with "completed": false and the signal as the reason, says
// in one line how to resume, and exits with 128 + 15 = 143, as a shell
// reports a process ended by SIGTERM. Resumed, it gives bit for bit the
// history.csv and final restart file of an uninterrupted run.
//
// The run is the highly constrained block, 16 x 32, P1P1 PFEM (200 steps,
// through the holes that open and close at the indenter corner), in a child
// process; the parent sends SIGTERM once the child has written 50 steps,
// so the step at which it stops depends on timing. Restart files are
// written every 100 output steps only, so that the stop falls between them
// and the reused LU factors matter. "stop after steps" at a step between
// restart files (the same stop without a signal) is checked the same way.
#include "../signal_test_tools.h"
#include "solid_test_tools.h"

#include <filesystem>

namespace
{
  const std::vector<std::string> common = {"--set",
                                           "geometry/rows=16",
                                           "--set",
                                           "geometry/columns=32",
                                           "--set",
                                           "remeshing/l_char=0.05",
                                           "--set",
                                           "restart/every=100",
                                           "--set",
                                           "output/vtu every=0",
                                           "--set",
                                           "output/print timing=false"};

  std::vector<std::string>
  arguments(const std::string &directory, std::vector<std::string> extra = {})
  {
    std::vector<std::string> all = {test_tools::scene_file(
                                      "highly_constrained_block"),
                                    "--output",
                                    directory};
    all.insert(all.end(), common.begin(), common.end());
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  }

  void
  compare(const std::string &name,
          const std::string &uninterrupted,
          const std::string &resumed)
  {
    std::cout << name << ": history.csv identical to the uninterrupted run: "
              << (test_tools::same_file_content(uninterrupted + "/history.csv",
                                                resumed + "/history.csv")
                    ? "yes"
                    : "no")
              << "; final restart files identical: "
              << (test_tools::same_file_content(uninterrupted + "/restart.bin",
                                                resumed + "/restart.bin")
                    ? "yes"
                    : "no")
              << std::endl;
  }
} // namespace

int
main()
{
  // Nothing of an earlier run of this test may be mistaken for progress.
  for (const std::string directory :
       {"uninterrupted", "interrupted", "stopped"})
    std::filesystem::remove_all(directory);
  std::string log;
  test_tools::run_application(arguments("uninterrupted"), &log);

  test_tools::stop_with_sigterm(
    [&]() {
      std::string child_log;
      return test_tools::run_application(arguments("interrupted"), &child_log);
    },
    "interrupted",
    51,
    "uninterrupted");

  const int resumed = test_tools::run_application(
    arguments("interrupted", {"--set", "restart/resume=true"}), &log);
  std::cout << "resumed run exit status " << resumed << std::endl;
  compare("stopped by SIGTERM", "uninterrupted", "interrupted");

  // Stopped after 37 steps as asked (no restart file is due there).
  test_tools::run_application(arguments("stopped",
                                        {"--set", "time/stop after steps=37"}),
                              &log);
  test_tools::run_application(arguments("stopped",
                                        {"--set", "restart/resume=true"}),
                              &log);
  compare("stopped after 37 steps", "uninterrupted", "stopped");
  return 0;
}
