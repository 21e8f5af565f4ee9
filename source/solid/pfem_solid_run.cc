#include <surfin/base/application.h>
#include <surfin/base/binary_io.h>
#include <surfin/base/interrupt.h>
#include <surfin/solid/pfem_solid.h>
#include <surfin/solid/time_loop.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace surfin
{
  namespace solid
  {
    namespace
    {
      using base::read_binary;
      using base::write_binary;

      const std::string csv_header =
        "step,time,load_factor,reaction_force_y,monitor_uy,newton_iterations,"
        "dt,n_elements,n_changed_elements,n_rollbacks,n_points,"
        "n_points_inserted,n_points_removed,reaction_force_x\n";

      // Bumped whenever the layout of the state changes (0002: plastic
      // history per quadrature point; 0003: the solver history after the
      // state; 0004: the points' temperature; 0005: the horizontal reaction;
      // 0006: the events; 0007: the points' stress rate and the corrected
      // contact statuses).
      constexpr std::uint64_t restart_magic = 0x73757266696e0007ull;

      /// The number of bodies (distinct groups) of @p cloud.
      unsigned int
      n_bodies(const remeshing::PointCloud &cloud)
      {
        std::vector<unsigned int> groups(cloud.group);
        std::sort(groups.begin(), groups.end());
        return std::unique(groups.begin(), groups.end()) - groups.begin();
      }
    } // namespace


    RunSummary
    PFEMSolid::run()
    {
      write_used_parameters(prm, parameters.output_directory);
      const std::string csv_file = start_run(
        state,
        parameters,
        csv_header,
        [&]() { read_restart(); },
        [&]() {
          create_initial_state();
          if (parameters.vtu_every > 0)
            write_vtu(state->output_index);
        },
        parameters.end_time,
        [&](double) { return parameters.output_interval; });

      std::cout << "asperity_shearing: "
                << element_type_name(parameters.element)
                << (parameters.remesh ? " PFEM" : " FEM") << ", "
                << state->cloud.size() << " points, "
                << state->mesh.cells.size() << " elements, " << n_dofs
                << " unknowns" << std::endl;

      // Separation: more connected parts (of at least 1 % of the cells)
      // than bodies.
      const unsigned int bodies = n_bodies(state->cloud);

      const double start_time = state->time;
      const double end        = parameters.end_time;
      const double eps        = 1e-12 * end;
      LoopProgress progress;
      RunSummary   summary;
      // The summary of the state reached, written to summary.json.
      const auto summarise = [&](const std::string &stop_reason) {
        summary.final_time             = state->time;
        summary.final_reaction_force   = state->reaction_force;
        summary.final_reaction_force_x = state->reaction_force_x;
        summary.final_monitor_uy       = state->monitor_uy;
        summary.n_steps                = state->step;
        summary.n_rollbacks            = state->n_rollbacks;
        summary.n_newton_iterations    = state->n_newton;
        summary.n_contact_corrections  = state->n_contact_corrections;
        summary.completed              = state->time >= end - eps;
        summary.stop_reason            = stop_reason;
        summary.contact                = contact_statistics;
        summary.event_steps            = state->event_steps;
        summary.event_times            = state->event_times;
        summary.n_parts        = remeshing::n_connected_parts(state->mesh);
        summary.steps_this_run = progress.steps_done;
        summary.loop_wall_time = progress.wall_time();
        write_summary(summary);
      };

      // One step of the PFEM (section 4.3), in order:
      // 1. solve it on the mesh of its start (Newton, solve_step);
      // 2. accept it: move the points, keep the history (accept_step);
      // 3. remesh: point insertion and removal, the CDT and alpha shape of
      //    each body, the transfer of the state (remesh);
      // 4. record it: events, history.csv, the next time step, the output
      //    and the progress line.
      TimeLoopStages stages;
      stages.advance = [&](const double target, const double dt) {
        // 1. Solve.
        const unsigned int iterations = solve_step(target, dt);
        if (contact)
          {
            contact_statistics = contact->statistics();
            // Before the contact mesh of the next step replaces this
            // one's.
            if (std::abs(target - state->next_output_time) <= eps)
              write_contact(state->output_index + 1);
          }
        const double reaction   = reaction_force(1);
        const double reaction_x = reaction_force(0);
        const double monitor    = monitor_displacement();
        // 2. Accept.
        accept_step(dt);
        // 3. Remesh.
        const RemeshStatistics remeshed =
          moves_mesh() ? remesh() : RemeshStatistics();
        const unsigned int n_changed = remeshed.n_changed_cells;
        if (remeshed.n_left_cells > 0)
          std::cout << "a part of " << remeshed.n_left_cells
                    << " cells has left the cut-out at t = " << target
                    << " and is removed" << std::endl;

        // 4. Record.
        State &s = *state;
        s.time   = target;
        s.step += 1;
        s.n_newton += iterations;
        s.n_contact_corrections += contact_statistics.n_corrected;
        s.reaction_force   = reaction;
        s.reaction_force_x = reaction_x;
        s.monitor_uy       = monitor;
        // Each event is looked for until it happened (the parts
        // cost a pass over the cells).
        const auto happened = [&](const unsigned int event) {
          switch (event)
            {
              case 0:
                return contact && contact_statistics.n_active > 0;
              case 1:
                return remeshed.n_separated_cells > 0;
              case 2:
                // A part of at least 1 % of the cells: a few cells
                // cut off at a crack are no separated chip.
                return remeshing::n_connected_parts(s.mesh,
                                                    s.mesh.cells.size() / 100 +
                                                      1) > bodies;
              default:
                return contact && contact_statistics.n_active_self_contact > 0;
            }
        };
        for (unsigned int e = 0; e < RunSummary::event_names.size(); ++e)
          if (s.event_steps[e] == 0 && happened(e))
            {
              s.event_steps[e] = s.step;
              s.event_times[e] = s.time;
              std::cout << std::defaultfloat << std::setprecision(8)
                        << RunSummary::event_names[e] << " at step " << s.step
                        << ", t = " << s.time << std::endl;
            }
        std::ostringstream row;
        row << std::setprecision(12) << s.step << ',' << s.time << ','
            << load_factor(s.time) << ',' << reaction << ',' << monitor << ','
            << iterations << ',' << dt << ',' << s.mesh.cells.size() << ','
            << n_changed << ',' << s.n_rollbacks << ',' << s.cloud.size() << ','
            << remeshed.n_inserted << ',' << remeshed.n_removed << ','
            << reaction_x << '\n';
        s.csv_rows += row.str();
        std::ofstream(csv_file, std::ios::app) << row.str();

        s.n_easy_steps = iterations < 6 ? s.n_easy_steps + 1 : 0;
        if (parameters.growth_after_easy_steps > 0 &&
            s.n_easy_steps >= parameters.growth_after_easy_steps &&
            s.dt < parameters.output_interval)
          {
            s.dt           = std::min(2.0 * s.dt, parameters.output_interval);
            s.n_easy_steps = 0;
          }
        const bool at_output = std::abs(s.time - s.next_output_time) <= eps;
        if (at_output)
          {
            ++s.output_index;
            s.next_output_time =
              std::min(s.next_output_time + parameters.output_interval, end);
            if (iterations < 6 && s.dt < parameters.output_interval)
              s.dt = std::min(2.0 * s.dt, parameters.output_interval);
            if (parameters.vtu_every > 0 &&
                s.output_index % parameters.vtu_every == 0)
              write_vtu(s.output_index);
            if (parameters.writes_restart(s.output_index, s.time >= end - eps))
              {
                // Without the solver history, which the run then
                // forgets too: the refreshed factors pay for
                // themselves (doc/benchmarks.md), and the file stays
                // small.
                write_restart(false);
                forget_solver_history();
              }
          }

        print_step_line(std::cout,
                        s.step,
                        s.time,
                        dt,
                        iterations,
                        s.mesh.cells.size(),
                        n_changed,
                        parameters.point_adaptivity.enable,
                        remeshed.n_inserted,
                        remeshed.n_removed);
        if (contact)
          std::cout << "  contact " << contact_statistics.n_active << "/"
                    << contact_statistics.n_elements
                    << "  F_x = " << std::setprecision(6) << reaction_x;
        std::cout << "  F_y = " << std::setprecision(6) << reaction
                  << "  u_y = " << monitor;
        if (parameters.print_timing)
          {
            const double elapsed = progress.wall_time();
            const double done    = (s.time - start_time) / (end - start_time);
            print_eta(std::cout,
                      100.0 * s.time / end,
                      elapsed * (1.0 - done) / std::max(done, 1e-12));
          }
        std::cout << std::endl;
      };
      stages.prepare_retry = [&]() {
        state->n_easy_steps = 0;
        setup_system();
        forget_solver_history();
      };
      stages.write_restart = [&]() { write_restart(true); };
      stages.summarise     = summarise;
      run_time_loop(state,
                    {end,
                     parameters.minimum_time_step,
                     parameters.stop_after_steps,
                     parameters.output_directory},
                    stages,
                    progress);

      std::cout << std::setprecision(10)
                << "final time = " << summary.final_time
                << "\nfinal reaction force F_y = "
                << summary.final_reaction_force
                << "\nfinal monitor u_y = " << summary.final_monitor_uy
                << "\nsteps = " << summary.n_steps
                << ", rollbacks = " << summary.n_rollbacks
                << ", Newton iterations = " << summary.n_newton_iterations
                << std::endl;
      if (parameters.print_timing)
        computing_timer.print_summary();
      return summary;
    }


    void
    PFEMSolid::write_summary(const RunSummary &summary) const
    {
      const auto times =
        computing_timer.get_summary_data(dealii::TimerOutput::total_wall_time);
      const auto calls =
        computing_timer.get_summary_data(dealii::TimerOutput::n_calls);
      auto time_of = [&](const std::string &section) {
        const auto it = times.find(section);
        return it == times.end() ? 0.0 : it->second;
      };
      const auto    factorisations = calls.find("solve: LU factorisation");
      std::ofstream out(parameters.output_directory + "/summary.json");
      out << std::setprecision(12) << "{\n"
          << "  \"element\": \"" << element_type_name(parameters.element)
          << "\",\n"
          << "  \"method\": \"" << (parameters.remesh ? "PFEM" : "FEM")
          << "\",\n"
          << "  \"completed\": " << (summary.completed ? "true" : "false")
          << ",\n"
          << "  \"stop_reason\": \"" << summary.stop_reason << "\",\n"
          << "  \"final_time\": " << summary.final_time << ",\n"
          << "  \"final_reaction_force_y\": " << summary.final_reaction_force
          << ",\n"
          << "  \"final_reaction_force_x\": " << summary.final_reaction_force_x
          << ",\n"
          << "  \"final_monitor_uy\": " << summary.final_monitor_uy << ",\n"
          << "  \"connected_parts\": " << summary.n_parts << ",\n"
          << "  \"steps\": " << summary.n_steps << ",\n"
          << "  \"rollbacks\": " << summary.n_rollbacks << ",\n"
          << "  \"newton_iterations\": " << summary.n_newton_iterations << ",\n"
          << "  \"steps_this_run\": " << summary.steps_this_run << ",\n"
          << "  \"lu_factorisations_this_run\": "
          << (factorisations == calls.end() ? 0 : factorisations->second)
          << ",\n"
          << "  \"wall_time_seconds\": {\"time_loop\": "
          << summary.loop_wall_time
          << ", \"remeshing\": " << time_of("remeshing")
          << ", \"transfer\": " << time_of("transfer")
          << ", \"assembly\": " << time_of("assembly")
          << ", \"solve\": " << time_of("solve")
          << ", \"solve_lu_factorisation\": "
          << time_of("solve: LU factorisation")
          << ", \"output\": " << time_of("output")
          << ", \"contact_mesh\": " << time_of("contact mesh") << "}";
      out << ",\n  \"events\": {";
      for (unsigned int e = 0; e < RunSummary::event_names.size(); ++e)
        {
          out << (e > 0 ? ", " : "") << '"' << RunSummary::event_names[e]
              << "\": ";
          if (summary.event_steps[e] == 0)
            out << "null";
          else
            out << "{\"step\": " << summary.event_steps[e]
                << ", \"time\": " << summary.event_times[e] << "}";
        }
      out << "}";
      if (contact)
        out << ",\n  \"contact\": {\"elements\": " << summary.contact.n_elements
            << ", \"active\": " << summary.contact.n_active
            << ", \"statuses_corrected_by_newton\": "
            << summary.n_contact_corrections
            << ", \"min_pressure\": " << summary.contact.min_pressure
            << ", \"max_pressure\": " << summary.contact.max_pressure << "}";
      out << "\n}\n";
    }


    namespace
    {
      /// Every field of the run state, in restart-file order, for reading
      /// and writing alike.
      template <typename StateType, typename Visitor>
      void
      visit_state(StateType &s, Visitor &&field)
      {
        field(s.time);
        field(s.dt);
        field(s.next_output_time);
        field(s.step);
        field(s.output_index);
        field(s.n_rollbacks);
        field(s.n_newton);
        field(s.n_contact_corrections);
        field(s.n_easy_steps);
        field(s.reaction_force);
        field(s.reaction_force_x);
        field(s.monitor_uy);
        field(s.event_steps);
        field(s.event_times);
        remeshing::for_each_point_array(s.cloud, field);
        remeshing::for_each_mesh_array(s.mesh, field);
        field(s.history);
        field(s.solution);
        field(s.old_solution);
        field(s.velocity);
        field(s.csv_rows);
        field(s.vtu_records);
      }
    } // namespace


    void
    PFEMSolid::write_restart(const bool with_solver_history) const
    {
      base::write_restart_file(
        parameters.output_directory + "/restart.bin",
        restart_magic,
        [&](std::ostream &out) {
          visit_state(*state,
                      [&](const auto &field) { write_binary(out, field); });
          // The solver history: the rates of the last step, the points
          // remeshed since the factorisation and the factorised matrix.
          write_binary(out, static_cast<std::uint8_t>(with_solver_history));
          if (with_solver_history)
            {
              write_binary(out, quadratic_rate);
              write_binary(
                out,
                std::vector<std::uint8_t>(remeshed_since_factorisation.begin(),
                                          remeshed_since_factorisation.end()));
              write_binary(out, static_cast<std::uint8_t>(tangent_lu_valid));
              if (tangent_lu_valid)
                tangent_lu.write(out);
            }
        });
    }


    void
    PFEMSolid::read_restart()
    {
      const std::string file = parameters.output_directory + "/restart.bin";
      std::ifstream     in =
        base::open_restart_file(file, restart_magic, "asperity_shearing");
      state = std::make_unique<State>();
      visit_state(*state, [&](auto &field) { read_binary(in, field); });
      std::uint8_t with_solver_history = 0;
      read_binary(in, with_solver_history);
      if (!in)
        throw std::runtime_error("the restart file " + file + " is truncated");

      setup_system();
      if (with_solver_history)
        {
          std::vector<std::uint8_t> marks;
          std::uint8_t              lu_valid = 0;
          read_binary(in, quadratic_rate);
          read_binary(in, marks);
          read_binary(in, lu_valid);
          remeshed_since_factorisation.assign(marks.begin(), marks.end());
          if (lu_valid)
            tangent_lu.read(in);
          tangent_lu_valid = lu_valid;
          if (!in)
            throw std::runtime_error("the restart file " + file +
                                     " is truncated");
        }
    }
  } // namespace solid
} // namespace surfin
