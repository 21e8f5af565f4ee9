// A deposition run stopped by SIGTERM finishes the step it is in, writes its
// restart file and summary.json ("completed": false, the signal as the
// reason), says in one line on stderr how to resume and exits with 143 (128
// + 15, as a shell reports a process ended by SIGTERM). Resumed, it writes
// bit for bit the history.csv and final restart file of an uninterrupted
// run. The run is the gravity current with P1P1, point insertion and
// removal and remeshing at every step (about 140 steps), in a child process;
// the parent sends SIGTERM once the child has written 40 steps, so the step at
// which it stops depends on timing, and restart files are written only
// every 10 outputs, so that the stop falls between them.
#include <deal.II/base/multithread_info.h>

#include <sys/types.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "deposition_test_tools.h"

namespace
{
  std::string
  content(const std::string &file)
  {
    std::ifstream      in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::size_t
  lines(const std::string &file)
  {
    const std::string text = content(file);
    return std::count(text.begin(), text.end(), '\n');
  }

  /// ded_deposition on the gravity-current scene into @p directory, with
  /// its progress lines discarded; returns the exit code.
  int
  run(const std::string &directory, const bool resume)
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
  for (const std::string directory : {"uninterrupted", "interrupted"})
    std::filesystem::remove_all(directory);
  run("uninterrupted", false);

  const pid_t child = fork();
  if (child == 0)
    {
      if (!std::freopen("interrupted-stderr.txt", "w", stderr))
        _exit(1);
      _exit(run("interrupted", false));
    }
  // Header and 40 steps written: the time loop is running.
  const auto start = std::chrono::steady_clock::now();
  while (lines("interrupted/history.csv") < 41 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  kill(child, SIGTERM);
  int status = 0;
  waitpid(child, &status, 0);
  std::cout << "exit status "
            << (WIFEXITED(status) ? std::to_string(WEXITSTATUS(status))
                                  : "none (killed by the signal)")
            << std::endl;
  const std::string summary = content("interrupted/summary.json");
  const auto        has     = [&](const std::string &text) {
    return summary.find(text) != std::string::npos ? "yes" : "no";
  };
  std::cout << "summary: not completed " << has("\"completed\": false")
            << ", stop reason SIGTERM " << has("\"stop_reason\": \"SIGTERM\"")
            << std::endl;
  const std::string message = content("interrupted-stderr.txt");
  std::cout << "one line on stderr that says how to resume: "
            << (std::count(message.begin(), message.end(), '\n') == 1 &&
                    message.find("stopped by SIGTERM") != std::string::npos &&
                    message.find("restart/resume=true") != std::string::npos
                  ? "yes"
                  : "no")
            << std::endl;
  std::cout << "stopped before the end: "
            << (lines("interrupted/history.csv") <
                    lines("uninterrupted/history.csv")
                  ? "yes"
                  : "no")
            << std::endl;

  std::cout << "resumed run exit status " << run("interrupted", true)
            << std::endl;
  std::cout << "history.csv identical to the uninterrupted run: "
            << (content("uninterrupted/history.csv") ==
                    content("interrupted/history.csv")
                  ? "yes"
                  : "no")
            << "; final restart files identical: "
            << (content("uninterrupted/restart.bin") ==
                    content("interrupted/restart.bin")
                  ? "yes"
                  : "no")
            << std::endl;
}
