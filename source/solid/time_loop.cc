#include <surfin/base/application.h>
#include <surfin/base/input_error.h>
#include <surfin/solid/time_loop.h>

#include <iomanip>

namespace surfin
{
  namespace solid
  {
    void
    RunOutputParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Bool;
      using dealii::Patterns::Integer;
      prm.enter_subsection("output");
      {
        prm.declare_entry("directory",
                          "output",
                          dealii::Patterns::Anything(),
                          "Folder for all results; created if missing.");
        prm.declare_entry("vtu every",
                          "1",
                          Integer(0),
                          "Write the VTU files at every n-th output time (0: "
                          "none).");
        prm.declare_entry("print timing",
                          "true",
                          Bool(),
                          "Print the ETA and the timing summary (off in "
                          "tests, whose output must not depend on the "
                          "machine).");
      }
      prm.leave_subsection();

      prm.enter_subsection("restart");
      {
        prm.declare_entry("resume",
                          "false",
                          Bool(),
                          "Continue from restart.bin in the output folder.");
        prm.declare_entry(
          "every",
          "1",
          Integer(1),
          "Write restart.bin at every n-th output time, at the end time, and "
          "when the run stops after 'time/stop after steps' or on "
          "SIGINT/SIGTERM. A run resumed from it repeats the uninterrupted "
          "run bit for bit; resumed from the one at the end time with a later "
          "end time, it goes on to that.");
      }
      prm.leave_subsection();
    }


    void
    RunOutputParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "output", [&]() {
        output_directory = prm.get("directory");
        vtu_every        = prm.get_integer("vtu every");
        print_timing     = prm.get_bool("print timing");
      });
      in_subsection(prm, "restart", [&]() {
        resume        = prm.get_bool("resume");
        restart_every = prm.get_integer("every");
      });
    }


    void
    print_step_line(std::ostream      &out,
                    const unsigned int step,
                    const double       time,
                    const double       dt,
                    const unsigned int newton_iterations,
                    const unsigned int n_elements,
                    const unsigned int n_changed_elements,
                    const bool         adaptivity,
                    const unsigned int n_inserted,
                    const unsigned int n_removed)
    {
      out << "step " << std::setw(5) << step << "  t = " << std::scientific
          << std::setprecision(4) << time << "  dt = " << std::setprecision(3)
          << dt << std::defaultfloat << "  newton " << std::setw(2)
          << newton_iterations << "  elements " << n_elements << "  changed "
          << n_changed_elements;
      if (adaptivity)
        out << "  points +" << n_inserted << " -" << n_removed;
    }


    void
    print_eta(std::ostream &out, const double percent, const double seconds)
    {
      out << "  " << std::fixed << std::setprecision(1) << percent << "%  ETA "
          << format_duration(seconds) << std::defaultfloat;
    }
  } // namespace solid
} // namespace surfin
