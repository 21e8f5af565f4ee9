#include <surfin/base/application.h>
#include <surfin/base/binary_io.h>
#include <surfin/base/interrupt.h>
#include <surfin/deposition/deposition_pfem.h>
#include <surfin/solid/element_kernel.h>
#include <surfin/solid/time_loop.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace surfin
{
  namespace deposition
  {
    namespace
    {
      using base::read_binary;
      using base::write_binary;

      const std::string csv_header =
        "step,time,dt,newton_iterations,n_elements,n_changed_elements,"
        "n_points,n_rollbacks,min_temperature,max_temperature,"
        "max_melt_fraction,max_speed,bead_half_width,bead_height,"
        "wetting_angle,n_points_inserted,n_points_removed,stream_mass,"
        "connection_mass,internal_energy,external_heat,surface_heat_loss,"
        "sink_heat,step_deformation\n";

      // Bumped whenever the layout of the state changes (04: the points'
      // stress rate).
      constexpr std::uint64_t restart_magic = 0x73757266444544'04ull;

      /// Every field of the run state, in restart-file order.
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
        field(s.has_moved);
        field(s.has_melted);
        field(s.results.peak_temperature);
        field(s.results.peak_temperature_time);
        field(s.results.peak_melt_fraction);
        field(s.results.deposition_end_time);
        field(s.results.solidification_end_time);
        field(s.results.temperature_at_solidification_end);
        field(s.results.bead_half_width);
        field(s.results.bead_height);
        field(s.results.wetting_angle);
        field(s.results.initial_stream_mass);
        field(s.results.stream_mass);
        field(s.results.connection_mass);
        field(s.results.initial_internal_energy);
        field(s.results.internal_energy);
        field(s.results.external_heat);
        field(s.results.surface_heat_loss);
        field(s.results.sink_heat);
        remeshing::for_each_point_array(s.cloud, field);
        remeshing::for_each_mesh_array(s.mesh, field);
        field(s.history);
        field(s.csv_rows);
        field(s.vtu_records);
      }
    } // namespace


    DepositionSummary
    DepositionPFEM::run()
    {
      write_used_parameters(prm, parameters.output_directory);
      const std::string csv_file = solid::start_run(
        state,
        parameters,
        csv_header,
        [&]() { read_restart(); },
        [&]() {
          create_initial_state();
          if (parameters.vtu_every > 0)
            write_vtu();
        },
        parameters.end_time,
        [&](const double time) { return parameters.output_interval_at(time); });
      std::cout << "ded_deposition: " << state->cloud.size() << " points, "
                << state->mesh.cells.size() << " elements, " << n_dofs
                << " unknowns" << std::endl;

      const double        end = parameters.end_time;
      const double        eps = 1e-12 * end;
      solid::LoopProgress progress;
      DepositionSummary   summary;
      const auto          summarise = [&](const std::string &stop_reason) {
        summary                     = state->results;
        summary.final_time          = state->time;
        summary.n_steps             = state->step;
        summary.n_rollbacks         = state->n_rollbacks;
        summary.n_newton_iterations = state->n_newton;
        summary.completed           = state->time >= end - eps;
        summary.stop_reason         = stop_reason;
        summary.steps_this_run      = progress.steps_done;
        summary.loop_wall_time      = progress.wall_time();
        write_summary(summary);
      };

      // One step: solve the coupled u-theta system, accept it (move the
      // points), remesh (connection zone, point insertion and removal,
      // transfer), and record what it reached.
      solid::TimeLoopStages stages;
      stages.advance = [&](const double target, const double dt) {
        const unsigned int iterations = solve_step(target, dt);
        accept_step(dt);
        const RemeshStatistics remeshed  = remesh();
        const unsigned int     n_changed = remeshed.n_changed_cells;

        State &s = *state;
        s.time   = target;
        s.step += 1;
        s.n_newton += iterations;
        if (iterations <= parameters.easy_newton_iterations)
          s.dt = std::min(2.0 * dt, parameters.maximum_time_step);
        if (parameters.maximum_step_deformation > 0.0 &&
            step_deformation * s.dt > parameters.maximum_step_deformation * dt)
          s.dt = std::max(parameters.minimum_time_step,
                          dt * parameters.maximum_step_deformation /
                            step_deformation);

        // What the step reached.
        const auto melt_fraction   = nodal_melt_fraction();
        double     min_temperature = 1e300, max_temperature = -1e300,
               max_melt = 0.0, max_speed = 0.0, half_width = 0.0, height = 0.0;
        const bool bead_is_stream = scene->has_connection_zone();
        for (unsigned int p = 0; p < s.cloud.size(); ++p)
          {
            min_temperature = std::min(min_temperature, s.cloud.temperature[p]);
            max_temperature = std::max(max_temperature, s.cloud.temperature[p]);
            max_melt        = std::max(max_melt, melt_fraction[p]);
            max_speed       = std::max(max_speed, s.cloud.velocity[p].norm());
            if (!bead_is_stream || s.cloud.group[p] == remeshing::stream_group)
              {
                half_width = std::max(half_width, s.cloud.X[p][0]);
                height     = std::max(height, s.cloud.X[p][1]);
              }
          }
        auto &r = s.results;
        if (max_temperature > r.peak_temperature)
          {
            r.peak_temperature      = max_temperature;
            r.peak_temperature_time = s.time;
          }
        r.peak_melt_fraction = std::max(r.peak_melt_fraction, max_melt);
        r.bead_half_width    = half_width;
        r.bead_height        = height;
        const auto mass      = group_masses();
        r.stream_mass        = mass[1];
        r.connection_mass    = mass[2];
        r.internal_energy    = internal_energy();
        if (scene->has_connection_zone())
          r.wetting_angle = bead_wetting_angle();
        if (max_speed > parameters.stopped_speed)
          s.has_moved = true;
        if (s.has_moved && r.deposition_end_time < 0 &&
            max_speed <= parameters.stopped_speed)
          r.deposition_end_time = s.time;
        if (max_melt > 0.5)
          s.has_melted = true;
        if (s.has_melted && r.solidification_end_time < 0 &&
            max_melt < parameters.solidified_fraction)
          {
            r.solidification_end_time           = s.time;
            r.temperature_at_solidification_end = max_temperature;
          }

        std::ostringstream row;
        row << std::setprecision(10) << s.step << ',' << s.time << ',' << dt
            << ',' << iterations << ',' << s.mesh.cells.size() << ','
            << n_changed << ',' << s.cloud.size() << ',' << s.n_rollbacks << ','
            << min_temperature << ',' << max_temperature << ',' << max_melt
            << ',' << max_speed << ',' << half_width << ',' << height << ','
            << r.wetting_angle << ',' << remeshed.n_inserted << ','
            << remeshed.n_removed << ',' << r.stream_mass << ','
            << r.connection_mass << ',' << r.internal_energy << ','
            << r.external_heat << ',' << r.surface_heat_loss << ','
            << r.sink_heat << ',' << step_deformation << '\n';
        s.csv_rows += row.str();
        std::ofstream(csv_file, std::ios::app) << row.str();

        if (std::abs(s.time - s.next_output_time) <= eps)
          {
            ++s.output_index;
            s.next_output_time = std::min(
              s.next_output_time + parameters.output_interval_at(s.time), end);
            if (parameters.vtu_every > 0 &&
                s.output_index % parameters.vtu_every == 0)
              write_vtu();
            if (parameters.writes_restart(s.output_index, s.time >= end - eps))
              write_restart();
          }

        solid::print_step_line(std::cout,
                               s.step,
                               s.time,
                               dt,
                               iterations,
                               s.mesh.cells.size(),
                               n_changed,
                               parameters.point_adaptivity.enable,
                               remeshed.n_inserted,
                               remeshed.n_removed);
        std::cout << std::setprecision(5) << "  max T = " << max_temperature
                  << "  max melt = " << max_melt << "  max |v| = " << max_speed;
        if (parameters.print_timing)
          {
            const double elapsed = progress.wall_time();
            // dt grows by orders of magnitude here (the impact
            // against the cooling): the ETA takes the mean wall time
            // of the steps so far times the fewest steps still
            // needed, not the pace per simulated time.
            const unsigned int remaining =
              parameters.steps_to_end(s.time, s.dt, s.next_output_time);
            solid::print_eta(std::cout,
                             100.0 * s.time / end,
                             elapsed * remaining / (progress.steps_done + 1));
          }
        std::cout << std::endl;
      };
      stages.prepare_retry = [&]() { setup_system(); };
      stages.write_restart = [&]() { write_restart(); };
      stages.summarise     = summarise;
      solid::run_time_loop(state,
                           {end,
                            parameters.minimum_time_step,
                            parameters.stop_after_steps,
                            parameters.output_directory},
                           stages,
                           progress);

      std::cout << std::setprecision(8) << "final time = " << summary.final_time
                << "\npeak temperature = " << summary.peak_temperature
                << " at t = " << summary.peak_temperature_time
                << "\npeak melt fraction = " << summary.peak_melt_fraction
                << "\nend of deposition stage: t = "
                << summary.deposition_end_time
                << "\nend of solidification stage: t = "
                << summary.solidification_end_time
                << ", max temperature then = "
                << summary.temperature_at_solidification_end
                << "\nbead half width = " << summary.bead_half_width
                << ", height = " << summary.bead_height
                << ", wetting angle = " << summary.wetting_angle;
      if (scene->has_connection_zone())
        std::cout << "\nstream mass = " << summary.stream_mass << " (initially "
                  << summary.initial_stream_mass
                  << "), connection zone mass = " << summary.connection_mass
                  << " (g per mm)";
      std::cout << "\nsteps = " << summary.n_steps
                << ", rollbacks = " << summary.n_rollbacks
                << ", Newton iterations = " << summary.n_newton_iterations
                << std::endl;
      if (parameters.print_timing)
        computing_timer.print_summary();
      return summary;
    }


    void
    DepositionPFEM::write_summary(const DepositionSummary &summary) const
    {
      const auto times =
        computing_timer.get_summary_data(dealii::TimerOutput::total_wall_time);
      auto time_of = [&](const std::string &section) {
        const auto it = times.find(section);
        return it == times.end() ? 0.0 : it->second;
      };
      std::ofstream out(parameters.output_directory + "/summary.json");
      out << std::setprecision(12) << "{\n"
          << "  \"completed\": " << (summary.completed ? "true" : "false")
          << ",\n"
          << "  \"stop_reason\": \"" << summary.stop_reason << "\",\n"
          << "  \"final_time\": " << summary.final_time << ",\n"
          << "  \"peak_temperature\": " << summary.peak_temperature << ",\n"
          << "  \"peak_temperature_time\": " << summary.peak_temperature_time
          << ",\n"
          << "  \"peak_melt_fraction\": " << summary.peak_melt_fraction << ",\n"
          << "  \"deposition_end_time\": " << summary.deposition_end_time
          << ",\n"
          << "  \"solidification_end_time\": "
          << summary.solidification_end_time << ",\n"
          << "  \"temperature_at_solidification_end\": "
          << summary.temperature_at_solidification_end << ",\n"
          << "  \"bead_half_width\": " << summary.bead_half_width << ",\n"
          << "  \"bead_height\": " << summary.bead_height << ",\n"
          << "  \"wetting_angle_degrees\": " << summary.wetting_angle << ",\n"
          << "  \"initial_stream_mass\": " << summary.initial_stream_mass
          << ",\n"
          << "  \"stream_mass\": " << summary.stream_mass << ",\n"
          << "  \"connection_mass\": " << summary.connection_mass << ",\n"
          << "  \"initial_internal_energy\": "
          << summary.initial_internal_energy << ",\n"
          << "  \"internal_energy\": " << summary.internal_energy << ",\n"
          << "  \"external_heat\": " << summary.external_heat << ",\n"
          << "  \"surface_heat_loss\": " << summary.surface_heat_loss << ",\n"
          << "  \"sink_heat\": " << summary.sink_heat << ",\n"
          << "  \"steps\": " << summary.n_steps << ",\n"
          << "  \"rollbacks\": " << summary.n_rollbacks << ",\n"
          << "  \"newton_iterations\": " << summary.n_newton_iterations << ",\n"
          << "  \"steps_this_run\": " << summary.steps_this_run << ",\n"
          << "  \"wall_time_seconds\": {\"time_loop\": "
          << summary.loop_wall_time << ", \"assembly\": " << time_of("assembly")
          << ", \"solve\": " << time_of("solve")
          << ", \"remeshing\": " << time_of("remeshing")
          << ", \"transfer\": " << time_of("transfer")
          << ", \"output\": " << time_of("output") << "}\n"
          << "}\n";
    }


    void
    DepositionPFEM::write_restart() const
    {
      base::write_restart_file(parameters.output_directory + "/restart.bin",
                               restart_magic,
                               [&](std::ostream &out) {
                                 visit_state(*state, [&](const auto &field) {
                                   write_binary(out, field);
                                 });
                               });
    }


    void
    DepositionPFEM::read_restart()
    {
      const std::string file = parameters.output_directory + "/restart.bin";
      std::ifstream     in =
        base::open_restart_file(file, restart_magic, "ded_deposition");
      state = std::make_unique<State>();
      visit_state(*state, [&](auto &field) { read_binary(in, field); });
      if (!in)
        throw std::runtime_error("the restart file " + file + " is truncated");
      setup_system();
    }
  } // namespace deposition
} // namespace surfin
