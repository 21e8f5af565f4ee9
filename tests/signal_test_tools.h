// The part of the signal tests that does not depend on the program: a run in
// a child process stopped by SIGTERM, and what the stop must leave behind.
#pragma once

#include "file_tools.h"

#include <sys/types.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <string>
#include <thread>
#include <unistd.h>

namespace test_tools
{
  inline std::size_t
  line_count(const std::string &file)
  {
    const std::string text = file_content(file);
    return std::count(text.begin(), text.end(), '\n');
  }

  /**
   * Runs @p run (a whole program run writing into @p directory) in a child
   * process with its stderr in "<directory>-stderr.txt", sends it SIGTERM
   * once its history.csv has @p lines_before_signal lines (header and
   * steps; at most 120 s of waiting), and prints what the stop left: the
   * exit status (143 = 128 + 15, as a shell reports SIGTERM), whether
   * summary.json says "not completed" with SIGTERM as the reason, whether
   * stderr holds the one line that says how to resume, and whether the run
   * stopped before the end of the uninterrupted run in @p uninterrupted.
   */
  inline void
  stop_with_sigterm(const std::function<int()> &run,
                    const std::string          &directory,
                    const std::size_t           lines_before_signal,
                    const std::string          &uninterrupted)
  {
    const pid_t child = fork();
    if (child == 0)
      {
        if (!std::freopen((directory + "-stderr.txt").c_str(), "w", stderr))
          _exit(1);
        _exit(run());
      }
    // The time loop is running once the steps are written.
    const auto start = std::chrono::steady_clock::now();
    while (line_count(directory + "/history.csv") < lines_before_signal &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    kill(child, SIGTERM);
    int status = 0;
    waitpid(child, &status, 0);
    std::cout << "exit status "
              << (WIFEXITED(status) ? std::to_string(WEXITSTATUS(status))
                                    : "none (killed by the signal)")
              << std::endl;
    const std::string summary = file_content(directory + "/summary.json");
    const auto        has     = [&](const std::string &text) {
      return summary.find(text) != std::string::npos ? "yes" : "no";
    };
    std::cout << "summary: not completed " << has("\"completed\": false")
              << ", stop reason SIGTERM " << has("\"stop_reason\": \"SIGTERM\"")
              << std::endl;
    const std::string message = file_content(directory + "-stderr.txt");
    std::cout << "one line on stderr that says how to resume: "
              << (std::count(message.begin(), message.end(), '\n') == 1 &&
                      message.find("stopped by SIGTERM") != std::string::npos &&
                      message.find("restart/resume=true") != std::string::npos
                    ? "yes"
                    : "no")
              << std::endl;
    std::cout << "stopped before the end: "
              << (line_count(directory + "/history.csv") <
                      line_count(uninterrupted + "/history.csv")
                    ? "yes"
                    : "no")
              << std::endl;
  }
} // namespace test_tools
