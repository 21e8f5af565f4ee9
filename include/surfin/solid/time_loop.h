#pragma once

#include <deal.II/base/parameter_handler.h>

#include <surfin/base/interrupt.h>
#include <surfin/solid/element_kernel.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace surfin
{
  namespace solid
  {
    /**
     * Where a time-stepped run writes its results and restart files
     * (subsections "output" and "restart" of the .prm): the same for every
     * PFEM application.
     */
    struct RunOutputParameters
    {
      std::string  output_directory = "output";
      unsigned int vtu_every        = 1;
      bool         print_timing     = true;
      bool         resume           = false;
      unsigned int restart_every    = 1;

      /// Declares the subsections "output" and "restart".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Whether output number @p output_index writes restart.bin: every
      /// restart_every-th, and the one at the end time (@p at_end), from
      /// which a run can go on to a later end time.
      bool
      writes_restart(const unsigned int output_index, const bool at_end) const
      {
        return at_end || output_index % restart_every == 0;
      }
    };


    /// What the time loop of one program run has done so far: the steps
    /// and the wall time since it started, for the ETA and summary.json.
    struct LoopProgress
    {
      std::chrono::steady_clock::time_point wall_start =
        std::chrono::steady_clock::now();
      /// Accepted steps of this program run (a resumed run counts from 0).
      unsigned int steps_done = 0;

      /// Seconds since wall_start.
      double
      wall_time() const
      {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                             wall_start)
          .count();
      }
    };


    /// Where the time loop ends and when it gives up.
    struct TimeLoopLimits
    {
      double end_time;
      double minimum_time_step;
      /// Stop (with a restart file) after this many steps; 0: never.
      unsigned int stop_after_steps;
      /// Named in the messages: where the restart file and summary are.
      std::string output_directory;
    };


    /**
     * What a PFEM application does in its time loop. The loop itself
     * (run_time_loop) is the same for every application; these are the
     * parts that differ.
     */
    struct TimeLoopStages
    {
      /// Solves the step from the state's time to @p target (dt = @p dt),
      /// accepts it and records it: time, step, dt for the next step,
      /// output, the progress line. Throws StepFailure if the step cannot
      /// be completed; it is then undone.
      std::function<void(double target, double dt)> advance;
      /// After a failed step was undone, before the retry: forget what was
      /// built for the failed step. What it changes in the state is part of
      /// the state the retry (and a later rollback) starts from.
      std::function<void()> prepare_retry;
      /// Writes the restart file of the state (on a stop between steps).
      std::function<void()> write_restart;
      /// Writes summary.json of the state with @p stop_reason ("end time
      /// reached", "stop after steps", "time step below the minimum" or the
      /// signal).
      std::function<void(const std::string &stop_reason)> summarise;
    };


    /**
     * The start of a run: with "restart/resume" the state of the restart
     * file (@p read_restart), otherwise the initial state and its first
     * output (@p create_initial_state) with an empty history of
     * @p csv_header; history.csv then holds the state's rows. Returns the
     * path of history.csv, to which the run appends its rows.
     *
     * A run resumed from the restart file it wrote at its end time, with a
     * later end time @p end_time, continues to it: its next output time,
     * which stood at the old end, moves on by @p output_interval_at (the
     * output interval at a time).
     */
    template <typename State>
    std::string
    start_run(std::unique_ptr<State>                   &state,
              const RunOutputParameters                &output,
              const std::string                        &csv_header,
              const std::function<void()>              &read_restart,
              const std::function<void()>              &create_initial_state,
              const double                              end_time,
              const std::function<double(double time)> &output_interval_at)
    {
      if (output.resume)
        {
          read_restart();
          if (state->next_output_time <= state->time)
            state->next_output_time =
              std::min(state->time + output_interval_at(state->time), end_time);
          std::cout << "Resuming at t = " << state->time << " (step "
                    << state->step << ")" << std::endl;
        }
      else
        {
          create_initial_state();
          state->csv_rows = csv_header;
        }
      const std::string history_file = output.output_directory + "/history.csv";
      std::ofstream(history_file) << state->csv_rows;
      return history_file;
    }


    /// The start of a step's progress line: step, time, dt, Newton
    /// iterations, elements and changed elements, and with @p adaptivity
    /// the points inserted and removed.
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
                    const unsigned int n_removed);

    /// The end of a progress line: the share of the end time reached and
    /// the estimated wall time still needed.
    void
    print_eta(std::ostream &out, const double percent, const double seconds);


    /**
     * The adaptive time loop of the PFEM applications, from the state's
     * time to the end time:
     *
     * 1. Between steps, a SIGINT/SIGTERM (base::InterruptHandler) or
     *    "stop after steps" stops the run with a restart file; the signal
     *    also throws base::Interrupted.
     * 2. A step ends at the next output time at the latest.
     * 3. A step that fails is undone: the run goes back to the last
     *    accepted state and retries with half the time step, and says so.
     *    Below the minimum time step it writes summary.json and stops with
     *    an error; the last output and restart file stay as they are.
     *
     * Every way out writes summary.json, with signals still caught.
     *
     * @p State is copied to keep the last accepted state; it has the
     * members time, dt, next_output_time, step and n_rollbacks.
     */
    template <typename State>
    void
    run_time_loop(std::unique_ptr<State> &state,
                  const TimeLoopLimits   &limits,
                  const TimeLoopStages   &stages,
                  LoopProgress           &progress)
    {
      const double                 eps  = 1e-12 * limits.end_time;
      State                        good = *state;
      const base::InterruptHandler interrupt_handler;
      while (state->time < limits.end_time - eps)
        {
          if (const int signal = base::InterruptHandler::received())
            {
              stages.write_restart();
              stages.summarise(base::signal_name(signal));
              std::ostringstream message;
              message << "stopped by " << base::signal_name(signal)
                      << " after step " << state->step
                      << " (t = " << state->time
                      << "); the restart file and summary.json are in "
                      << limits.output_directory
                      << ", resume with --set \"restart/resume=true\"";
              throw base::Interrupted(signal, message.str());
            }
          if (limits.stop_after_steps > 0 &&
              progress.steps_done == limits.stop_after_steps)
            {
              stages.write_restart();
              std::cout << "Stopping after " << progress.steps_done
                        << " steps as asked; resume with restart/resume = "
                           "true"
                        << std::endl;
              break;
            }

          const double target =
            std::min(state->time + state->dt, state->next_output_time);
          const double dt = target - state->time;
          try
            {
              stages.advance(target, dt);
              good = *state;
              ++progress.steps_done;
            }
          catch (const StepFailure &failure)
            {
              *state    = good;
              state->dt = dt / 2.0;
              ++state->n_rollbacks;
              stages.prepare_retry();
              good = *state;
              // The progress line may leave the stream at a fixed precision.
              std::cout << std::defaultfloat << std::setprecision(8)
                        << "step at t = " << target << " failed ("
                        << failure.what()
                        << "); retrying from t = " << state->time
                        << " with dt = " << state->dt << std::endl;
              if (state->dt < limits.minimum_time_step)
                {
                  stages.summarise("time step below the minimum");
                  throw std::runtime_error(
                    "the time step fell below the minimum time step " +
                    std::to_string(limits.minimum_time_step) +
                    " at t = " + std::to_string(state->time) +
                    "; the last output and the restart file in " +
                    limits.output_directory + " are kept");
                }
            }
        }
      stages.summarise(state->time >= limits.end_time - eps
                         ? "end time reached"
                         : "stop after steps");
    }
  } // namespace solid
} // namespace surfin
