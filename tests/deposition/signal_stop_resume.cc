// A deposition run stopped by SIGTERM finishes the step it is in, writes its
// restart file and summary.json ("completed": false, the signal as the
// reason), says in one line on stderr how to resume and exits with 143 (128
// + 15, as a shell reports a process ended by SIGTERM). Resumed, it writes
// bit for bit the history.csv and final restart file of an uninterrupted
// run. The run is the gravity current with P1P1, point insertion and
// removal and remeshing at every step (about 140 steps), in a child process;
// the parent sends SIGTERM once the child has written 40 steps, so the step at
// which it stops depends on timing, and restart files are written only
// every 10 outputs, so that the stop falls between them. A run that reached
// its end time (and wrote its restart file there) and is resumed with a
// later one goes on to it, again bit for bit.
#include <deal.II/base/multithread_info.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "../signal_test_tools.h"
#include "deposition_test_tools.h"

namespace
{
  /// ded_deposition on the gravity-current scene into @p directory, with
  /// its progress lines discarded; returns the exit code.
  int
  run(const std::string              &directory,
      const bool                      resume,
      const std::vector<std::string> &settings = {})
  {
    std::vector<std::string> arguments = {deposition_test::scene_file(
                                            "gravity_current"),
                                          "--output",
                                          directory,
                                          "--set",
                                          "restart/every=10",
                                          "--set",
                                          "output/vtu every=0",
                                          "--set",
                                          "output/print timing=false"};
    if (resume)
      arguments.insert(arguments.end(), {"--set", "restart/resume=true"});
    for (const auto &setting : settings)
      arguments.insert(arguments.end(), {"--set", setting});
    std::ostringstream    log;
    std::streambuf *const console = std::cout.rdbuf(log.rdbuf());
    const int             code    = deposition_test::run_program(arguments);
    std::cout.rdbuf(console);
    return code;
  }
} // namespace

int
main()
{
  dealii::MultithreadInfo::set_thread_limit(1);
  for (const std::string directory :
       {"uninterrupted", "interrupted", "continued"})
    std::filesystem::remove_all(directory);
  run("uninterrupted", false);

  test_tools::stop_with_sigterm([]() { return run("interrupted", false); },
                                "interrupted",
                                41,
                                "uninterrupted");

  std::cout << "resumed run exit status " << run("interrupted", true)
            << std::endl;
  std::cout << "history.csv identical to the uninterrupted run: "
            << (test_tools::same_file_content("uninterrupted/history.csv",
                                              "interrupted/history.csv")
                  ? "yes"
                  : "no")
            << "; final restart files identical: "
            << (test_tools::same_file_content("uninterrupted/restart.bin",
                                              "interrupted/restart.bin")
                  ? "yes"
                  : "no")
            << std::endl;

  // A finished run goes on to a later end time: the run to half the end
  // time (an output time that is not a restart output) resumed without
  // that setting.
  run("continued", false, {"time/end time=1.5e7"});
  std::cout << "run to t = 1.5e7 ms continued to 3e7 ms, exit status "
            << run("continued", true) << "; history.csv and final restart "
            << "file identical to the uninterrupted run: "
            << (test_tools::same_file_content("uninterrupted/history.csv",
                                              "continued/history.csv") &&
                    test_tools::same_file_content("uninterrupted/restart.bin",
                                                  "continued/restart.bin")
                  ? "yes"
                  : "no")
            << std::endl;
}
