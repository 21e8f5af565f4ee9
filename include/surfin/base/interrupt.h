#pragma once

#include <csignal>
#include <stdexcept>
#include <string>

namespace surfin
{
  namespace base
  {
    /**
     * While an object of this class lives, SIGINT (Ctrl-C) and SIGTERM do
     * not end the process at once but are recorded: a run asks received()
     * between its steps and then stops cleanly, with a restart file and its
     * summary, instead of losing the steps since its last restart file. A
     * second signal of the same kind ends the process at once (the default
     * action is restored when the first arrives). The previous handlers are
     * restored on destruction.
     */
    class InterruptHandler
    {
    public:
      InterruptHandler();
      ~InterruptHandler();
      InterruptHandler(const InterruptHandler &) = delete;
      InterruptHandler &
      operator=(const InterruptHandler &) = delete;

      /// The signal received since construction, 0 if none.
      static int
      received();

    private:
      struct sigaction previous_interrupt, previous_terminate;
    };

    /// "SIGINT", "SIGTERM" or "signal N".
    std::string
    signal_name(const int signal);

    /**
     * What a run throws when it stopped on a signal after writing its
     * restart file and summary; run_application() prints the message and
     * returns 128 + the signal number, the exit status a shell reports for
     * a process ended by that signal.
     */
    class Interrupted : public std::runtime_error
    {
    public:
      Interrupted(const int signal, const std::string &message)
          : std::runtime_error(message)
          , signal(signal)
      {
      }

      const int signal;
    };
  } // namespace base
} // namespace surfin
