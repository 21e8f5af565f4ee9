#include <surfin/base/interrupt.h>

namespace surfin
{
  namespace base
  {
    namespace
    {
      volatile std::sig_atomic_t received_signal = 0;

      extern "C" void
      record_signal(const int signal)
      {
        received_signal = signal;
        // A second signal of this kind ends the process at once.
        std::signal(signal, SIG_DFL);
      }
    } // namespace


    InterruptHandler::InterruptHandler()
    {
      received_signal         = 0;
      struct sigaction action = {};
      action.sa_handler       = record_signal;
      sigemptyset(&action.sa_mask);
      sigaction(SIGINT, &action, &previous_interrupt);
      sigaction(SIGTERM, &action, &previous_terminate);
    }


    InterruptHandler::~InterruptHandler()
    {
      sigaction(SIGINT, &previous_interrupt, nullptr);
      sigaction(SIGTERM, &previous_terminate, nullptr);
    }


    int
    InterruptHandler::received()
    {
      return received_signal;
    }


    std::string
    signal_name(const int signal)
    {
      switch (signal)
        {
          case SIGINT:
            return "SIGINT";
          case SIGTERM:
            return "SIGTERM";
          default:
            return "signal " + std::to_string(signal);
        }
    }
  } // namespace base
} // namespace surfin
