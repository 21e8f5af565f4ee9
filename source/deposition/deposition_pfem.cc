#include <deal.II/base/parallel.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/data_out.h>

#include <surfin/base/application.h>
#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_pfem.h>
#include <surfin/deposition/wetting_angle.h>
#include <surfin/solid/element_kernel.h>
#include <surfin/solid/point_sparsity.h>
#include <surfin/thermal/heat_balance.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <sstream>

namespace surfin
{
  namespace deposition
  {
    using dealii::types::global_dof_index;
    using remeshing::Point2;
    using solid::StepFailure;
    constexpr global_dof_index invalid_dof = dealii::numbers::invalid_dof_index;
    /// Unknowns per point: u_x, u_y, theta, and phi for the u-phi-theta
    /// element.
    constexpr unsigned int temperature_component = 2;
    constexpr unsigned int phi_component         = 3;

    namespace
    {
      /**
       * Run @p action(k) for every cell k on all threads; a StepFailure in
       * one of them is rethrown after the loop (the first in cell order is
       * not guaranteed, but any failure fails the step).
       */
      void
      for_all_cells(const unsigned int                             n_cells,
                    const std::function<void(const unsigned int)> &action)
      {
        std::atomic<bool> failed(false);
        std::mutex        message_mutex;
        std::string       message;
        dealii::parallel::apply_to_subranges(
          0u,
          n_cells,
          [&](const unsigned int begin, const unsigned int end) {
            for (unsigned int k = begin; k < end && !failed; ++k)
              try
                {
                  action(k);
                }
              catch (const StepFailure &failure)
                {
                  std::lock_guard<std::mutex> lock(message_mutex);
                  if (!failed)
                    message = failure.what();
                  failed = true;
                }
          },
          64);
        if (failed)
          throw StepFailure(message);
      }


      /// The largest |F_step - I| (Frobenius) over the cells of @p mesh,
      /// F_step the deformation of each cell's vertex triangle from @p from
      /// to @p to.
      double
      largest_cell_deformation(const remeshing::Mesh     &mesh,
                               const std::vector<Point2> &from,
                               const std::vector<Point2> &to)
      {
        double largest = 0.0;
        for (const auto &cell : mesh.cells)
          {
            dealii::Tensor<2, 2> edges_from, edges_to;
            for (unsigned int e = 0; e < 2; ++e)
              for (unsigned int c = 0; c < 2; ++c)
                {
                  edges_from[c][e] = from[cell[e + 1]][c] - from[cell[0]][c];
                  edges_to[c][e]   = to[cell[e + 1]][c] - to[cell[0]][c];
                }
            const dealii::Tensor<2, 2> F =
              edges_to * dealii::invert(edges_from);
            largest = std::max(largest,
                               (F - dealii::unit_symmetric_tensor<2>()).norm());
          }
        return largest;
      }
    } // namespace


    void
    DepositionPFEM::declare_parameters(dealii::ParameterHandler &prm)
    {
      DepositionParameters::declare_parameters(prm);
      declare_scene_parameters(prm);
    }


    DepositionPFEM::DepositionPFEM(dealii::ParameterHandler &prm)
        : parameters([&]() {
          DepositionParameters p;
          p.parse_parameters(prm);
          return p;
        }())
        , prm(prm)
        , scene(create_scene(prm))
        , element(parameters.element)
        , n_components(parameters.element.mixed ? 4 : 3)
        , dofs_per_cell(3 * n_components)
        , fe(dealii::FE_SimplexP<2>(1), n_components)
        , quadrature(solid::three_point_triangle_rule())
        , computing_timer(std::cout,
                          dealii::TimerOutput::never,
                          dealii::TimerOutput::wall_times)
    {
      prepare_output_directory(parameters.output_directory);
      if (parameters.resume)
        require_parameter(std::filesystem::exists(parameters.output_directory +
                                                  "/restart.bin"),
                          "restart/resume",
                          "is true, but there is no restart file " +
                            parameters.output_directory + "/restart.bin");
    }


    DepositionPFEM::~DepositionPFEM() = default;


    remeshing::Mesh
    DepositionPFEM::generate_mesh(
      const std::vector<std::array<unsigned int, 2>> &constrained_edges) const
    {
      const auto &cloud = state->cloud;
      // Convex hull: the stream and the plate are meshed across the gap
      // between their previous boundaries (the connection zone).
      if (scene->has_connection_zone())
        return remeshing::generate_connected_mesh(cloud.X,
                                                  cloud.group,
                                                  constrained_edges,
                                                  parameters.alpha_shape,
                                                  parameters.connection,
                                                  cloud.d_avg);
      return remeshing::generate_alpha_shape_mesh(cloud.X,
                                                  constrained_edges,
                                                  parameters.alpha_shape,
                                                  cloud.d_avg);
    }


    void
    DepositionPFEM::create_initial_state()
    {
      state       = std::make_unique<State>();
      auto &cloud = state->cloud;
      scene->create_points(cloud);
      if (parameters.point_adaptivity.enable)
        for (const unsigned int group : parameters.point_adaptivity.groups)
          if (std::find(cloud.group.begin(), cloud.group.end(), group) ==
              cloud.group.end())
            throw InputError("remeshing/point adaptivity/groups",
                             "names point group " + std::to_string(group) +
                               ", which the scene does not have (plate: " +
                               std::to_string(remeshing::plate_group) +
                               ", stream: " +
                               std::to_string(remeshing::stream_group) + ")");

      // The Delaunay mesh of the seed points gives d_avg of (2.54) for the
      // first alpha shape.
      remeshing::AlphaShapeParameters keep_all;
      keep_all.alpha       = 1e30;
      keep_all.length_mode = remeshing::CharacteristicLength::constant;
      const remeshing::Mesh delaunay =
        remeshing::generate_alpha_shape_mesh(cloud.X, {}, keep_all, {});
      cloud.d_avg = remeshing::average_neighbour_distance(cloud.X, delaunay);
      state->mesh = generate_mesh(delaunay.boundary_edges);
      if (state->mesh.cells.empty())
        throw InputError("remeshing/alpha",
                         "rejects every triangle of the initial points");
      state->history.assign(state->mesh.cells.size() * quadrature.size(),
                            solid::ThermoMechanicalHistory());
      state->dt               = parameters.initial_time_step;
      state->next_output_time = parameters.output_interval;
      setup_system();
      const auto mass                        = group_masses();
      state->results.initial_stream_mass     = mass[1];
      state->results.stream_mass             = mass[1];
      state->results.connection_mass         = mass[2];
      state->results.initial_internal_energy = internal_energy();
      state->results.internal_energy = state->results.initial_internal_energy;
    }


    void
    DepositionPFEM::setup_system()
    {
      const auto &cloud = state->cloud;
      const auto &cells = state->mesh.cells;
      // Unknowns by point (point, then component); points in no cell have
      // none.
      std::vector<bool> in_mesh(cloud.size(), false);
      for (const auto &cell : cells)
        for (const unsigned int p : cell)
          in_mesh[p] = true;
      point_dofs.assign(cloud.size(),
                        {{invalid_dof, invalid_dof, invalid_dof, invalid_dof}});
      n_dofs = 0;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (in_mesh[p])
          for (unsigned int c = 0; c < n_components; ++c)
            point_dofs[p][c] = n_dofs++;
      cell_dof_indices.resize(cells.size() * dofs_per_cell);
      cell_parts.resize(cells.size());
      for (std::size_t k = 0; k < cells.size(); ++k)
        {
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            {
              const auto [c, v] = fe.system_to_component_index(i);
              cell_dof_indices[k * dofs_per_cell + i] =
                point_dofs[cells[k][v]][c];
            }
          cell_parts[k] =
            scene->part(remeshing::element_group(cells[k], cloud.group));
        }
      cell_geometry.reinit(fe, quadrature, cloud.X, cells);

      initialise_solution();
      make_constraints();
      solid::make_point_sparsity_pattern(
        cells, point_dofs, n_components, n_dofs, constraints, sparsity_pattern);
      system_matrix.reinit(sparsity_pattern);
      system_rhs.reinit(n_dofs);
    }


    void
    DepositionPFEM::initialise_solution()
    {
      const auto &cloud = state->cloud;
      solution.reinit(n_dofs);
      velocity.reinit(n_dofs);
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (point_dofs[p][0] != invalid_dof)
          {
            solution[point_dofs[p][temperature_component]] =
              state->cloud.temperature[p];
            if (parameters.element.mixed)
              solution[point_dofs[p][phi_component]] = cloud.phi[p];
            for (unsigned int c = 0; c < 2; ++c)
              velocity[point_dofs[p][c]] = cloud.velocity[p][c];
          }
      old_solution = solution;
    }


    void
    DepositionPFEM::make_constraints()
    {
      const auto &cloud = state->cloud;
      constraints.clear();
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (point_dofs[p][0] == invalid_dof)
            continue;
          const FieldCondition condition =
            scene->condition(cloud.boundary_tags[p]);
          for (unsigned int c = 0; c < condition.fixed.size(); ++c)
            if (condition.fixed[c])
              {
                const global_dof_index dof = point_dofs[p][c];
                // Displacements are held at the initial placement,
                // temperatures at the condition's value.
                const double target = c == temperature_component
                                        ? condition.temperature
                                        : -cloud.u[p][c];
                constraints.add_line(dof);
                constraints.set_inhomogeneity(dof, target - solution[dof]);
              }
        }
      constraints.close();
    }


    const thermal::SurfaceHeatLoss &
    DepositionPFEM::heat_loss_of(const unsigned int a,
                                 const unsigned int b) const
    {
      const auto &group = state->cloud.group;
      return group[a] == remeshing::plate_group &&
                 group[b] == remeshing::plate_group
               ? parameters.plate_heat_loss
               : parameters.stream_heat_loss;
    }


    std::array<double, 2>
    DepositionPFEM::assemble(const double time, const double dt)
    {
      dealii::TimerOutput::Scope timer(computing_timer, "assembly");
      const auto                &cells   = state->mesh.cells;
      const unsigned int         n_cells = cells.size();
      const double r_ext = scene->external_heat_source(time - dt, time);

      // The cell contributions in parallel, added in cell order.
      std::vector<dealii::FullMatrix<double>> cell_matrices(
        n_cells, dealii::FullMatrix<double>(dofs_per_cell));
      std::vector<dealii::Vector<double>> cell_residuals(
        n_cells, dealii::Vector<double>(dofs_per_cell));
      for_all_cells(n_cells, [&](const unsigned int k) {
        dealii::Vector<double> d(dofs_per_cell), d_old(dofs_per_cell),
          v(dofs_per_cell);
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          {
            const global_dof_index dof =
              cell_dof_indices[k * dofs_per_cell + i];
            d[i]     = solution[dof];
            d_old[i] = old_solution[dof];
            v[i]     = velocity[dof];
          }
        element.assemble(cell_geometry.cell(k),
                         state->history.cbegin() + k * quadrature.size(),
                         cell_parts[k],
                         d,
                         d_old,
                         v,
                         dt,
                         r_ext,
                         cell_residuals[k],
                         &cell_matrices[k]);
      });

      system_matrix = 0;
      system_rhs    = 0;
      dealii::Vector<double>        residual(n_dofs);
      std::vector<global_dof_index> dofs(dofs_per_cell);
      for (unsigned int k = 0; k < n_cells; ++k)
        {
          std::copy_n(cell_dof_indices.begin() + k * dofs_per_cell,
                      dofs_per_cell,
                      dofs.begin());
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            residual[dofs[i]] += cell_residuals[k][i];
          cell_residuals[k] *= -1.0;
          constraints.distribute_local_to_global(cell_matrices[k],
                                                 cell_residuals[k],
                                                 dofs,
                                                 system_matrix,
                                                 system_rhs,
                                                 true);
        }

      // Convection and radiation on the boundary the alpha shape found.
      const auto                   &cloud = state->cloud;
      dealii::FullMatrix<double>    edge_matrix(2, 2);
      dealii::Vector<double>        edge_residual(2);
      std::vector<global_dof_index> edge_dofs(2);
      surface_loss_rate = 0.0;
      for (const auto &[a, b] : state->mesh.boundary_edges)
        {
          if (!scene->loses_heat(cloud.boundary_tags[a],
                                 cloud.boundary_tags[b]))
            continue;
          edge_dofs = {point_dofs[a][temperature_component],
                       point_dofs[b][temperature_component]};
          thermal::surface_heat_loss_edge(cloud.X[a],
                                          cloud.X[b],
                                          solution[edge_dofs[0]],
                                          solution[edge_dofs[1]],
                                          heat_loss_of(a, b),
                                          edge_residual,
                                          &edge_matrix);
          for (unsigned int i = 0; i < 2; ++i)
            residual[edge_dofs[i]] += edge_residual[i];
          surface_loss_rate += edge_residual[0] + edge_residual[1];
          edge_residual *= -1.0;
          constraints.distribute_local_to_global(edge_matrix,
                                                 edge_residual,
                                                 edge_dofs,
                                                 system_matrix,
                                                 system_rhs,
                                                 true);
        }

      // The fixed temperatures take what the balance of their points
      // leaves: minus its residual.
      std::array<double, 2> norms = {{0.0, 0.0}};
      sink_rate                   = 0.0;
      for (global_dof_index i = 0; i < n_dofs; ++i)
        if (!constraints.is_constrained(i))
          norms[i % n_components == temperature_component] +=
            residual[i] * residual[i];
        else if (i % n_components == temperature_component)
          sink_rate -= residual[i];
      return {{std::sqrt(norms[0]), std::sqrt(norms[1])}};
    }


    unsigned int
    DepositionPFEM::solve_step(const double time, const double dt)
    {
      solution                    = old_solution;
      std::array<double, 2> first = {{0.0, 0.0}};
      // The largest displacement and temperature change of the last
      // correction.
      std::array<double, 2>  correction_size = {{0.0, 0.0}};
      dealii::Vector<double> correction(n_dofs);
      for (unsigned int iteration = 0;
           iteration <= parameters.max_newton_iterations;
           ++iteration)
        {
          make_constraints();
          const auto norms = assemble(time, dt);
          if (!std::isfinite(norms[0]) || !std::isfinite(norms[1]))
            throw StepFailure("the residual is not finite");
          if (iteration == 0)
            first = norms;
          else if ((norms[0] <=
                      std::max(parameters.relative_tolerance * first[0],
                               parameters.force_tolerance) &&
                    norms[1] <=
                      std::max(parameters.relative_tolerance * first[1],
                               parameters.heat_tolerance)) ||
                   (correction_size[0] <= parameters.displacement_tolerance &&
                    correction_size[1] <= parameters.temperature_tolerance))
            return iteration;
          if (iteration == parameters.max_newton_iterations)
            break;
          dealii::TimerOutput::Scope timer(computing_timer, "solve");
          tangent_lu.factorize(system_matrix);
          tangent_lu.vmult(correction, system_rhs);
          constraints.distribute(correction);
          solution += correction;
          correction_size = {{0.0, 0.0}};
          for (global_dof_index i = 0; i < n_dofs; ++i)
            {
              double &size =
                correction_size[i % n_components == temperature_component];
              size = std::max(size, std::abs(correction[i]));
            }
        }
      throw StepFailure("Newton did not converge in " +
                        std::to_string(parameters.max_newton_iterations) +
                        " iterations");
    }


    double
    DepositionPFEM::referential_volume(const std::size_t  cell,
                                       const unsigned int q) const
    {
      return cell_geometry.cell(cell).JxW(q) /
             determinant(
               state->history[cell * quadrature.size() + q].F_history);
    }


    double
    DepositionPFEM::quadrature_temperature(const std::size_t  cell,
                                           const unsigned int q) const
    {
      const auto &corners     = state->mesh.cells[cell];
      const auto &temperature = state->cloud.temperature;
      const auto &xi          = quadrature.point(q);
      return (1.0 - xi[0] - xi[1]) * temperature[corners[0]] +
             xi[0] * temperature[corners[1]] + xi[1] * temperature[corners[2]];
    }


    double
    DepositionPFEM::stress_free_volume(const std::size_t  cell,
                                       const unsigned int q) const
    {
      return element.law()
        .stress_free_volume(quadrature_temperature(cell, q), cell_parts[cell])
        .ratio;
    }


    double
    DepositionPFEM::internal_energy() const
    {
      const auto &law = element.law();
      double      U   = 0.0;
      for (std::size_t k = 0; k < state->mesh.cells.size(); ++k)
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          U +=
            law.internal_energy(quadrature_temperature(k, q), cell_parts[k]) *
            referential_volume(k, q);
      return U;
    }


    std::array<double, 3>
    DepositionPFEM::group_masses() const
    {
      const auto           &s     = *state;
      const auto           &cells = s.mesh.cells;
      std::array<double, 3> mass  = {{0.0, 0.0, 0.0}};
      for (std::size_t k = 0; k < cells.size(); ++k)
        {
          const double rho = element.law().density(cell_parts[k]);
          double      &m =
            mass[static_cast<unsigned int>(
                   remeshing::element_group(cells[k], s.cloud.group)) -
                 1];
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            m += rho * referential_volume(k, q);
        }
      return mass;
    }


    std::vector<dealii::Point<2>>
    DepositionPFEM::quadrature_points() const
    {
      const auto                   &X     = state->cloud.X;
      const auto                   &cells = state->mesh.cells;
      std::vector<dealii::Point<2>> points;
      points.reserve(cells.size() * quadrature.size());
      for (const auto &cell : cells)
        for (const auto &xi : quadrature.get_points())
          points.push_back(dealii::Point<2>((1.0 - xi[0] - xi[1]) * X[cell[0]] +
                                            xi[0] * X[cell[1]] +
                                            xi[1] * X[cell[2]]));
      return points;
    }


    void
    DepositionPFEM::accept_step(const double dt)
    {
      auto &s = *state;
      // The history at the end of the step, at the old quadrature points.
      std::vector<solid::ThermoMechanicalHistory> updated(s.history.size());
      for_all_cells(s.mesh.cells.size(), [&](const unsigned int k) {
        dealii::Vector<double> d(dofs_per_cell), d_old(dofs_per_cell);
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          {
            const global_dof_index dof =
              cell_dof_indices[k * dofs_per_cell + i];
            d[i]     = solution[dof];
            d_old[i] = old_solution[dof];
          }
        element.updated_history(cell_geometry.cell(k),
                                s.history.cbegin() + k * quadrature.size(),
                                cell_parts[k],
                                d,
                                d_old,
                                dt,
                                updated.begin() + k * quadrature.size());
      });

      if (parameters.elastic_reference)
        for (auto &h : updated)
          h = solid::elastic_reference(h);

      // What crossed the boundary in the step (of the converged state).
      double reference_volume = 0.0;
      for (std::size_t k = 0; k < s.mesh.cells.size(); ++k)
        for (unsigned int q = 0; q < quadrature.size(); ++q)
          reference_volume += referential_volume(k, q);
      s.results.external_heat +=
        scene->external_heat_source(s.time, s.time + dt) * reference_volume *
        dt;
      s.results.surface_heat_loss += surface_loss_rate * dt;
      s.results.sink_heat += sink_rate * dt;

      auto                     &cloud        = s.cloud;
      const std::vector<Point2> X_step_start = cloud.X;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (point_dofs[p][0] != invalid_dof)
          {
            for (unsigned int c = 0; c < 2; ++c)
              {
                const double delta = solution[point_dofs[p][c]];
                cloud.X[p][c] += delta;
                cloud.u[p][c] += delta;
                cloud.velocity[p][c] = delta / dt;
              }
            s.cloud.temperature[p] =
              solution[point_dofs[p][temperature_component]];
            if (parameters.element.mixed)
              cloud.phi[p] = solution[point_dofs[p][phi_component]];
          }
      step_deformation =
        largest_cell_deformation(s.mesh, X_step_start, cloud.X);

      if (!parameters.remesh)
        {
          s.history = std::move(updated);
          return;
        }
      // F_n and C_v for the transfer, at the moved quadrature points.
      old_states.tensor_kinds = {transfer::TensorKind::deformation,
                                 transfer::TensorKind::isochoric_deformation};
      // With the stress-free volume of each old point the new points can
      // be given the old point's elastic volume (remesh()).
      old_states.scalar_kinds = {transfer::ScalarKind::volume_ratio};
      old_states.positions    = quadrature_points();
      old_states.allocate();
      const unsigned int n_q = quadrature.size();
      for (std::size_t q = 0; q < updated.size(); ++q)
        {
          old_states.tensors[2 * q]     = updated[q].F_history;
          old_states.tensors[2 * q + 1] = updated[q].viscous_deformation;
          old_states.scalars[q]         = stress_free_volume(q / n_q, q % n_q);
        }
    }


    DepositionPFEM::RemeshStatistics
    DepositionPFEM::remesh()
    {
      auto            &s     = *state;
      auto            &cloud = s.cloud;
      RemeshStatistics statistics;
      if (!parameters.remesh)
        {
          // The same cells on the moved points.
          cell_geometry.reinit(fe, quadrature, cloud.X, s.mesh.cells);
          initialise_solution();
          return statistics;
        }

      std::vector<unsigned int> kept_cell_origin;
      {
        dealii::TimerOutput::Scope timer(computing_timer, "remeshing");
        cloud.d_avg = remeshing::average_neighbour_distance(cloud.X, s.mesh);

        // Point insertion and removal (Algorithm 1) on the previous mesh;
        // the melt has no plastic strain.
        std::vector<std::array<unsigned int, 2>> constrained_edges =
          s.mesh.boundary_edges;
        std::vector<unsigned int> new_index;
        if (parameters.point_adaptivity.enable)
          {
            auto result =
              remeshing::adapt_points(cloud,
                                      s.mesh,
                                      std::vector<double>(cloud.size(), 0.0),
                                      parameters.point_adaptivity);
            statistics.n_inserted = result.n_inserted();
            statistics.n_removed  = result.n_removed();
            constrained_edges     = std::move(result.boundary_edges);
            new_index             = std::move(result.new_index);
          }

        remeshing::Mesh mesh;
        try
          {
            mesh = generate_mesh(constrained_edges);
          }
        catch (const std::exception &error)
          {
            // E.g. the previous boundary now crosses itself.
            throw StepFailure(std::string("remeshing failed: ") + error.what());
          }
        if (mesh.cells.empty())
          throw StepFailure("the alpha shape rejects every triangle");

        // Cells of the previous mesh that the new one keeps keep their
        // quadrature points.
        kept_cell_origin =
          remeshing::previous_cell_indices(s.mesh, new_index, mesh);
        statistics.n_changed_cells =
          std::count(kept_cell_origin.begin(),
                     kept_cell_origin.end(),
                     dealii::numbers::invalid_unsigned_int);

        // Points the alpha shape left without a cell leave the body.
        remeshing::remove_unused_points(cloud, mesh);
        s.mesh = std::move(mesh);
        setup_system();
      }

      dealii::TimerOutput::Scope timer(computing_timer, "transfer");
      transfer::QuadratureStates transferred;
      transferred.tensor_kinds      = old_states.tensor_kinds;
      transferred.scalar_kinds      = old_states.scalar_kinds;
      transferred.positions         = quadrature_points();
      const unsigned int        n_q = quadrature.size();
      std::vector<unsigned int> candidates(
        transferred.n_points(), dealii::numbers::invalid_unsigned_int);
      for (unsigned int c = 0; c < kept_cell_origin.size(); ++c)
        if (kept_cell_origin[c] != dealii::numbers::invalid_unsigned_int)
          for (unsigned int q = 0; q < n_q; ++q)
            candidates[c * n_q + q] = kept_cell_origin[c] * n_q + q;
      transfer::transfer_states(parameters.transfer,
                                old_states,
                                transferred,
                                candidates);
      s.history.resize(transferred.n_points());
      for (std::size_t q = 0; q < s.history.size(); ++q)
        {
          s.history[q].F_history = transferred.tensors[2 * q];
          s.history[q].viscous_deformation =
            dealii::symmetrize(transferred.tensors[2 * q + 1]);
          // A new point keeps the elastic volume J_n / J_free of the old
          // one at its own stress-free volume J_free (of its part at its
          // temperature): thermal and transformation stretches are not
          // history. A kept cell keeps its history as it is.
          if (parameters.carry_elastic_volume &&
              candidates[q] == dealii::numbers::invalid_unsigned_int)
            s.history[q].F_history *= std::cbrt(
              stress_free_volume(q / n_q, q % n_q) / transferred.scalars[q]);
          if (!(determinant(s.history[q].F_history) > 0))
            throw StepFailure("the transferred history has det F <= 0");
        }
      return statistics;
    }


    std::vector<std::vector<unsigned int>>
    DepositionPFEM::bead_outline() const
    {
      const auto &mesh  = state->mesh;
      const auto &cloud = state->cloud;
      // A free-surface edge (one that exchanges heat: not on the symmetry
      // line or a cut) with a stream point.
      const auto is_bead_surface = [&](const std::array<unsigned int, 2> &e) {
        return scene->loses_heat(cloud.boundary_tags[e[0]],
                                 cloud.boundary_tags[e[1]]) &&
               (cloud.group[e[0]] == remeshing::stream_group ||
                cloud.group[e[1]] == remeshing::stream_group);
      };
      std::vector<std::vector<unsigned int>> segments;
      for (unsigned int loop = 0; loop + 1 < mesh.loop_starts.size(); ++loop)
        {
          const unsigned int begin = mesh.loop_starts[loop],
                             n     = mesh.loop_starts[loop + 1] - begin;
          // Start the walk after an edge that is not bead surface, so that
          // no run is cut at the loop's first edge.
          unsigned int start = 0;
          for (unsigned int k = 0; k < n; ++k)
            if (!is_bead_surface(mesh.boundary_edges[begin + k]))
              {
                start = (k + 1) % n;
                break;
              }
          std::vector<unsigned int> run;
          for (unsigned int k = 0; k < n; ++k)
            {
              const auto &edge = mesh.boundary_edges[begin + (start + k) % n];
              if (is_bead_surface(edge))
                {
                  if (run.empty())
                    run.push_back(edge[0]);
                  run.push_back(edge[1]);
                }
              else if (!run.empty())
                {
                  segments.push_back(run);
                  run.clear();
                }
            }
          if (!run.empty())
            segments.push_back(run);
        }
      return segments;
    }


    double
    DepositionPFEM::bead_wetting_angle() const
    {
      const auto &X     = state->cloud.X;
      const auto &group = state->cloud.group;
      for (const auto &run : bead_outline())
        {
          // The contact line: a plate point followed by the bead surface.
          if (run.size() < 2 || group[run[0]] != remeshing::plate_group)
            continue;
          std::vector<Point2> surface;
          for (const unsigned int p : run)
            surface.push_back(X[p]);
          const double angle = wetting_angle(surface, parameters.wetting_flank);
          if (angle >= 0.0)
            return angle;
        }
      return -1.0;
    }


    void
    DepositionPFEM::write_outline(const std::string &file) const
    {
      std::ofstream out(file);
      out << "segment,x,y\n" << std::setprecision(10);
      const auto segments = bead_outline();
      for (unsigned int k = 0; k < segments.size(); ++k)
        for (const unsigned int p : segments[k])
          out << k << ',' << state->cloud.X[p][0] << ',' << state->cloud.X[p][1]
              << '\n';
    }


    std::vector<double>
    DepositionPFEM::nodal_melt_fraction() const
    {
      const materials::PartState any_part;
      std::vector<double>        fraction(state->cloud.temperature.size());
      for (std::size_t p = 0; p < fraction.size(); ++p)
        fraction[p] = element.law()
                        .caloric_response(state->cloud.temperature[p],
                                          state->cloud.temperature[p],
                                          1.0,
                                          any_part)
                        .melt_fraction;
      return fraction;
    }


    void
    DepositionPFEM::write_vtu()
    {
      dealii::TimerOutput::Scope timer(computing_timer, "output");
      auto                      &s     = *state;
      const auto                &cloud = s.cloud;

      dealii::Triangulation<2> triangulation;
      remeshing::build_triangulation(cloud.X,
                                     s.mesh,
                                     cloud.boundary_tags,
                                     triangulation);
      dealii::DoFHandler<2> dof_handler(triangulation);
      dof_handler.distribute_dofs(fe);
      const auto             melt_fraction = nodal_melt_fraction();
      dealii::Vector<double> nodal(dof_handler.n_dofs());
      dealii::Vector<double> point_melt_fraction(dof_handler.n_dofs());
      const std::size_t      n_cells = s.mesh.cells.size();
      dealii::Vector<double> cell_melt_fraction(n_cells), cell_group(n_cells);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          const unsigned int k = cell->active_cell_index();
          for (unsigned int v = 0; v < 3; ++v)
            {
              const unsigned int p = cell->vertex_index(v);
              for (unsigned int c = 0; c < 2; ++c)
                nodal[cell->vertex_dof_index(v, c)] = cloud.u[p][c];
              nodal[cell->vertex_dof_index(v, temperature_component)] =
                s.cloud.temperature[p];
              if (parameters.element.mixed)
                nodal[cell->vertex_dof_index(v, phi_component)] = cloud.phi[p];
              cell_melt_fraction[k] += melt_fraction[p] / 3.0;
            }
          cell_group[k] = static_cast<double>(
            remeshing::element_group(s.mesh.cells[k], cloud.group));
        }

      std::vector<std::string> names = {"displacement",
                                        "displacement",
                                        "temperature"};
      using DCI =
        dealii::DataComponentInterpretation::DataComponentInterpretation;
      std::vector<DCI> interpretation = {
        dealii::DataComponentInterpretation::component_is_part_of_vector,
        dealii::DataComponentInterpretation::component_is_part_of_vector,
        dealii::DataComponentInterpretation::component_is_scalar};
      if (parameters.element.mixed)
        {
          names.push_back("phi");
          interpretation.push_back(
            dealii::DataComponentInterpretation::component_is_scalar);
        }
      dealii::DataOut<2> data_out;
      data_out.attach_dof_handler(dof_handler);
      data_out.add_data_vector(nodal,
                               names,
                               dealii::DataOut<2>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(cell_melt_fraction,
                               "melt_fraction",
                               dealii::DataOut<2>::type_cell_data);
      data_out.add_data_vector(cell_group,
                               "element_group",
                               dealii::DataOut<2>::type_cell_data);
      const dealii::MappingFE<2> mapping(dealii::FE_SimplexP<2>(1));
      data_out.build_patches(mapping, 1);

      std::ostringstream name;
      name << "solution-" << std::setw(5) << std::setfill('0') << s.output_index
           << ".vtu";
      std::ofstream file(parameters.output_directory + "/" + name.str());
      data_out.write_vtu(file);
      if (scene->has_connection_zone())
        {
          std::ostringstream outline;
          outline << parameters.output_directory << "/outline-" << std::setw(5)
                  << std::setfill('0') << s.output_index << ".csv";
          write_outline(outline.str());
        }
      s.vtu_records.emplace_back(s.time, name.str());
      std::ofstream pvd(parameters.output_directory + "/solution.pvd");
      dealii::DataOutBase::write_pvd_record(pvd, s.vtu_records);
    }
  } // namespace deposition
} // namespace surfin
