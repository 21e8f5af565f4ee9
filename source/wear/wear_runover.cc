#include <deal.II/base/parallel.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/data_out.h>

#include <surfin/base/application.h>
#include <surfin/base/binary_io.h>
#include <surfin/base/input_error.h>
#include <surfin/base/interrupt.h>
#include <surfin/base/mpi_gather.h>
#include <surfin/solid/inexact_newton.h>
#include <surfin/wear/block_mesh.h>
#include <surfin/wear/sheet_rezoning.h>
#include <surfin/wear/wear_runover.h>

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace surfin
{
  namespace wear
  {
    namespace
    {
      /// A passover stopped by SIGINT/SIGTERM between its increments.
      struct PassoverInterrupted
      {
        int signal;
      };


      /// Young's modulus from the bulk and shear moduli.
      double
      youngs_modulus(const materials::ElasticModuli &moduli)
      {
        const double K = moduli.bulk_modulus, G = moduli.shear_modulus;
        return 9.0 * K * G / (3.0 * K + G);
      }
    } // namespace


    template <int dim>
    void
    WearRunover<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      WearRunoverParameters::declare_parameters(prm);
    }


    template <int dim>
    WearRunover<dim>::WearRunover(dealii::ParameterHandler &prm,
                                  const MPI_Comm            communicator)
        : prm(prm)
        , communicator(communicator)
        // Without MPI initialised (a serial caller), one process.
        , n_processes(dealii::Utilities::MPI::job_supports_mpi()
                        ? dealii::Utilities::MPI::n_mpi_processes(communicator)
                        : 1)
        , this_process(
            dealii::Utilities::MPI::job_supports_mpi()
              ? dealii::Utilities::MPI::this_mpi_process(communicator)
              : 0)
        , fe(dealii::FE_Q<dim>(1), dim)
        , computing_timer(std::cout,
                          dealii::TimerOutput::never,
                          dealii::TimerOutput::wall_times)
    {
      parameters.parse_parameters(prm, dim);
      if (distributed() && parameters.tool_model.elastic())
        throw InputError("tool/model",
                         "= elastic runs on one MPI process only (the "
                         "elastic tool is solved in one piece)");
      period_x      = parameters.tool.period_x();
      period_z      = parameters.tool.period_z();
      area          = dim == 3 ? period_x * period_z : period_x;
      applied_force = parameters.contact_pressure * area;

      tool_surface =
        std::make_unique<ToolSurface<dim>>(parameters.tool,
                                           parameters.element_size,
                                           parameters.grid_spacing_factor *
                                             parameters.element_size,
                                           parameters.periodic_tool_wear);
      material =
        std::make_unique<materials::SolidMaterial>(parameters.material);
      element = std::make_unique<solid::FBarElement<dim>>(*material);
      const double penalty = parameters.penalty_factor *
                             youngs_modulus(parameters.material.moduli()) /
                             parameters.element_size;
      contact = std::make_unique<RigidSurfaceContact<dim>>(*tool_surface,
                                                           parameters.friction,
                                                           penalty,
                                                           penalty);
      if (parameters.tool_model.elastic())
        elastic_tool =
          std::make_unique<ElasticTool<dim>>(*tool_surface,
                                             parameters.tool_model,
                                             parameters.element_size);
      make_grid();
      setup_system();
    }


    template <int dim>
    void
    WearRunover<dim>::make_grid()
    {
      const double l_e    = parameters.element_size;
      const double bottom = tool_surface->top();
      const double height = parameters.height_factor * period_x;
      std::vector<std::vector<double>> steps(dim);
      auto                             uniform = [&](const double length) {
        const unsigned int n = static_cast<unsigned int>(
          std::ceil(length / (parameters.contact_element_factor * l_e) - 1e-9));
        return std::vector<double>(n, length / n);
      };
      steps[0] = uniform(period_x);
      steps[1] = graded_steps(height,
                              parameters.contact_element_factor * l_e,
                              parameters.top_element_factor * l_e);
      dealii::Point<dim> p1, p2;
      p1[1] = bottom;
      p2[0] = period_x;
      p2[1] = bottom + height;
      if (dim == 3)
        {
          steps[2]    = uniform(period_z);
          p2[dim - 1] = period_z;
        }
      // colorize: x = 0 / x = lambda are 0 / 1, bottom / top 2 / 3, z = 0 /
      // z = lambda_lat 4 / 5.
      if (distributed())
        triangulation =
          std::make_unique<dealii::parallel::distributed::Triangulation<dim>>(
            communicator);
      else
        triangulation = std::make_unique<dealii::Triangulation<dim>>();
      dealii::GridGenerator::subdivided_hyper_rectangle(
        *triangulation, steps, p1, p2, true);
      if (distributed())
        {
          // p4est's mesh: the coarse mesh is the mesh (it is never refined),
          // its cells shared out along p4est's space-filling curve; the
          // periodic faces make the neighbours across x = 0 / lambda (and
          // z) ghosts of each other.
          std::vector<dealii::GridTools::PeriodicFacePair<
            typename dealii::Triangulation<dim>::cell_iterator>>
            pairs;
          dealii::GridTools::collect_periodic_faces(
            *triangulation, 0, 1, 0, pairs);
          if (dim == 3)
            dealii::GridTools::collect_periodic_faces(
              *triangulation, 4, 5, dim - 1, pairs);
          triangulation->add_periodicity(pairs);
        }
      initial_vertices = triangulation->get_vertices();
      grid_vertices    = initial_vertices;
    }


    template <int dim>
    void
    WearRunover<dim>::make_constraints(
      const dealii::AffineConstraints<double> &periodicity,
      dealii::AffineConstraints<double>       &constraints,
      const bool                               for_updates,
      const bool                               fix_master) const
    {
      // The lines of this process' relevant unknowns (on several processes
      // the top's lists hold all processes' unknowns), and of the master and
      // its anchor: a process whose top is tied to the master must hold
      // the master's line as well, even without the master's cell, or it
      // would add its top's rows to the master's row while the master is
      // held in the closing stage.
      dealii::IndexSet lines = locally_relevant_dofs;
      for (const auto dof : {master_dof, closing_anchor_dof})
        if (dof != dealii::numbers::invalid_dof_index)
          lines.add_index(dof);
      constraints.reinit(lines);
      constraints.merge(periodicity);
      auto free = [&](const dealii::types::global_dof_index dof) {
        return lines.is_element(dof) && !constraints.is_constrained(dof);
      };
      // u_z = 0 on the top (empty unless fixed in z, 3d).
      for (const auto dof : top_z_dofs)
        if (free(dof))
          constraints.add_line(dof);
      for (const auto dof : top_y_dofs)
        if (dof != master_dof && free(dof))
          {
            constraints.add_line(dof);
            constraints.add_entry(dof, master_dof, 1.0);
          }
      if (for_updates)
        {
          for (const auto dof : top_x_dofs)
            if (free(dof))
              constraints.add_line(dof);
          if (fix_master)
            {
              if (free(master_dof))
                constraints.add_line(master_dof);
              if (closing_anchor_dof != dealii::numbers::invalid_dof_index &&
                  free(closing_anchor_dof))
                constraints.add_line(closing_anchor_dof);
            }
        }
      constraints.close();
    }


    template <int dim>
    void
    WearRunover<dim>::setup_system()
    {
      dof_handler.reinit(*triangulation);
      dof_handler.distribute_dofs(fe);
      locally_owned_dofs = dof_handler.locally_owned_dofs();
      dealii::DoFTools::extract_locally_relevant_dofs(dof_handler,
                                                      locally_relevant_dofs);

      // The top's unknowns of all processes (each process finds those of
      // its own and its ghost cells).
      auto top_dofs = [&](const unsigned int component) {
        const dealii::IndexSet here = dealii::DoFTools::extract_boundary_dofs(
          dof_handler,
          fe.component_mask(dealii::FEValuesExtractors::Scalar(component)),
          {3});
        std::vector<dealii::types::global_dof_index> all =
          base::all_gather_concatenated(
            std::vector<dealii::types::global_dof_index>(here.begin(),
                                                         here.end()),
            communicator);
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        return all;
      };
      top_x_dofs = top_dofs(0);
      top_y_dofs = top_dofs(1);
      top_z_dofs.clear();
      if (dim == 3 && parameters.top_fixed_in_z)
        top_z_dofs = top_dofs(dim - 1);
      is_x_dof.assign(dof_handler.n_dofs(), false);
      is_y_dof.assign(dof_handler.n_dofs(), false);
      std::vector<dealii::types::global_dof_index> cell_dofs(
        fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (!cell->is_artificial())
          {
            cell->get_dof_indices(cell_dofs);
            for (unsigned int i = 0; i < cell_dofs.size(); ++i)
              {
                const unsigned int c   = fe.system_to_component_index(i).first;
                is_x_dof[cell_dofs[i]] = c == 0;
                is_y_dof[cell_dofs[i]] = c == 1;
              }
          }

      dealii::AffineConstraints<double> periodicity(locally_relevant_dofs);
      make_x_z_periodicity_constraints(dof_handler, periodicity);
      // A process sees the periodic pairs of its own and its ghost cells
      // only; an unknown on a ghost cell may be tied on its owner by a pair
      // this process does not see (at the edges and corners in 3d).
      if (distributed())
        periodicity.make_consistent_in_parallel(locally_owned_dofs,
                                                locally_relevant_dofs,
                                                communicator);
      periodicity.close();
      periodic_pairs.clear();
      for (const auto &line : periodicity.get_lines())
        if (line.entries.size() == 1 && line.entries[0].second == 1.0)
          periodic_pairs.emplace_back(line.index, line.entries[0].first);
      // The master carrying the top's u_y: the first top u_y that
      // periodicity leaves free (the smallest of the processes' first,
      // each from the unknowns it owns).
      master_dof = dealii::numbers::invalid_dof_index;
      for (const auto dof : top_y_dofs)
        if (locally_owned_dofs.is_element(dof) &&
            !periodicity.is_constrained(dof))
          {
            master_dof = dof;
            break;
          }
      master_dof = dealii::Utilities::MPI::min(master_dof, communicator);
      closing_anchor_dof = dealii::numbers::invalid_dof_index;
      if (dim == 3 && !parameters.top_fixed_in_z)
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (!cell->is_artificial())
            for (const unsigned int v : cell->vertex_indices())
              if (cell->vertex_dof_index(v, 1) == master_dof)
                closing_anchor_dof = cell->vertex_dof_index(v, dim - 1);
      closing_anchor_dof =
        dealii::Utilities::MPI::min(closing_anchor_dof, communicator);
      make_constraints(periodicity, solution_constraints, false, false);
      make_constraints(periodicity, force_control_constraints, true, false);
      make_constraints(periodicity, closing_constraints, true, true);
      newton_constraints = &force_control_constraints;

      // Rows of this process' couplings: its relevant unknowns and the
      // master, which the top's u_y of every process is tied to.
      dealii::IndexSet rows = locally_relevant_dofs;
      rows.add_index(master_dof);
      dealii::DynamicSparsityPattern dsp(dof_handler.n_dofs(),
                                         dof_handler.n_dofs(),
                                         rows);
      if (distributed())
        {
          // The couplings of this process' cells, sent to the owners of
          // their rows.
          dealii::DoFTools::make_sparsity_pattern(dof_handler,
                                                  dsp,
                                                  force_control_constraints,
                                                  false);
          dealii::SparsityTools::distribute_sparsity_pattern(dsp,
                                                             locally_owned_dofs,
                                                             communicator,
                                                             rows);
          distributed_system = std::make_unique<DistributedSystem>();
          distributed_system->matrix.reinit(locally_owned_dofs,
                                            locally_owned_dofs,
                                            dsp,
                                            communicator);
          distributed_system->rhs.reinit(locally_owned_dofs, communicator);
          distributed_system->update.reinit(locally_owned_dofs, communicator);
        }
      else
        {
          dealii::DoFTools::make_sparsity_pattern(dof_handler,
                                                  dsp,
                                                  force_control_constraints,
                                                  false);
          sparsity_pattern.copy_from(dsp);
          system_matrix.reinit(sparsity_pattern);
        }

      // 'solver/linear solver = automatic': see its documentation.
      using Method  = solid::TangentSolver::Method;
      linear_solver = parameters.linear_solver.value_or(
        dim == 2 && !distributed() ? Method::klu
        : dof_handler.n_dofs() < 10000 && !distributed()
          ? Method::gmres_with_reused_umfpack
          : Method::gmres_with_amg);
      if (distributed() && linear_solver != Method::gmres_with_amg)
        throw InputError(
          "solver/linear solver",
          std::string("= ") +
            (linear_solver == Method::klu       ? "KLU"
             : linear_solver == Method::umfpack ? "UMFPACK"
                                                : "GMRES with reused UMFPACK") +
            " factorises the tangent in one piece, but on several MPI "
            "processes it is distributed: choose 'GMRES with AMG' or "
            "'automatic'");
      const unsigned int gmres_iterations =
        parameters.gmres_iterations > 0           ? parameters.gmres_iterations
        : linear_solver == Method::gmres_with_amg ? 100
                                                  : 20;
      tangent_solver =
        std::make_unique<solid::TangentSolver>(linear_solver, gmres_iterations);
      std::vector<std::vector<bool>> translations;
      dealii::DoFTools::extract_constant_modes(dof_handler,
                                               dealii::ComponentMask(dim, true),
                                               translations);
      tangent_solver->set_near_null_space(translations);

      setup_reference_geometry();
    }


    template <int dim>
    void
    WearRunover<dim>::setup_reference_geometry()
    {
      setup_contact_faces();
      dealii::FEValues<dim> fe_values(fe,
                                      dealii::QGauss<dim>(2),
                                      dealii::update_gradients |
                                        dealii::update_JxW_values);
      dealii::FEValues<dim> center_values(fe,
                                          dealii::QGauss<dim>(1),
                                          dealii::update_gradients);
      cell_gradients.resize(triangulation->n_active_cells());
      own_cells.clear();
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            own_cells.push_back(cell);
            fe_values.reinit(cell);
            center_values.reinit(cell);
            cell_gradients[cell->active_cell_index()].fill(fe_values,
                                                           center_values);
          }
    }


    template <int dim>
    void
    WearRunover<dim>::setup_contact_faces()
    {
      const dealii::QGauss<dim - 1> face_quadrature(parameters.contact_points);
      dealii::FEFaceValues<dim>     face_values(fe,
                                            face_quadrature,
                                            dealii::update_values |
                                              dealii::update_quadrature_points |
                                              dealii::update_JxW_values);
      contact_faces.clear();
      n_contact_points = 0;
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->is_locally_owned() && cell->face(f)->at_boundary() &&
              cell->face(f)->boundary_id() == 2)
            {
              face_values.reinit(cell, f);
              ContactFace face;
              face.dofs.resize(fe.n_dofs_per_cell());
              cell->get_dof_indices(face.dofs);
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                {
                  std::vector<double> values(fe.n_dofs_per_cell());
                  for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
                    values[i] = face_values.shape_value(i, q);
                  face.shape.push_back(values);
                  face.reference_points.push_back(
                    face_values.quadrature_point(q));
                  face.JxW.push_back(face_values.JxW(q));
                }
              if (elastic_tool)
                add_tributary_offsets(cell->face(f), face);
              n_contact_points += face_quadrature.size();
              contact_faces.push_back(face);
            }
      responses.resize(n_contact_points);
    }


    template <int dim>
    void
    WearRunover<dim>::reset_sheet()
    {
      bool moved = false;
      if (parameters.periodic_tool_wear)
        {
          // The periodic wear lowers the whole tool (swept wear leaves the
          // tool under the sheet's start as it was): the sheet starts on
          // the highest point of the worn surface, as it did on the new one.
          const double lowering = tool_surface->lowering_of_highest_point();
          if (lowering != sheet_lowering)
            {
              initial_vertices = grid_vertices;
              for (auto &X : initial_vertices)
                X[1] -= lowering;
              sheet_lowering = lowering;
              moved          = true;
            }
        }
      if (sheet_rezoned || moved)
        {
          for (const auto &cell : triangulation->active_cell_iterators())
            for (const unsigned int v : cell->vertex_indices())
              cell->vertex(v) = initial_vertices[cell->vertex_index(v)];
          setup_reference_geometry();
          sheet_rezoned = false;
        }
      // Each passover factorises afresh, so that a run resumed from the
      // restart file of a passover repeats the uninterrupted one.
      tangent_solver->reset();
      const unsigned int n_q = dealii::Utilities::pow(2, dim);
      accepted.solution.reinit(dof_handler.n_dofs());
      accepted.plastic.assign(triangulation->n_active_cells() * n_q,
                              materials::PlasticState());
      accepted.contact.clear();
      for (const auto &face : contact_faces)
        for (const auto &X : face.reference_points)
          {
            ContactPointHistory<dim> history;
            history.position = X;
            accepted.contact.push_back(history);
          }
      trial           = accepted;
      updated_plastic = accepted.plastic;
    }


    template <int dim>
    double
    WearRunover<dim>::largest_strain() const
    {
      const dealii::QGauss<dim> quadrature(2);
      dealii::FEValues<dim> fe_values(fe, quadrature, dealii::update_gradients);
      const dealii::FEValuesExtractors::Vector displacement(0);
      std::vector<dealii::Tensor<2, dim>>      grad_u(quadrature.size());
      double                                   largest = 0.0;
      for (const auto &cell : own_cells)
        {
          fe_values.reinit(cell);
          fe_values[displacement].get_function_gradients(accepted.solution,
                                                         grad_u);
          for (const auto &H : grad_u)
            largest = std::max(largest, H.norm());
        }
      return dealii::Utilities::MPI::max(largest, communicator);
    }


    template <int dim>
    template <typename T>
    std::vector<T>
    WearRunover<dim>::all_cells(const std::vector<T> &per_point) const
    {
      if (!distributed())
        return per_point;
      const unsigned int        n_q = dealii::Utilities::pow(2, dim);
      std::vector<unsigned int> cells;
      std::vector<T>            own;
      for (const auto &cell : own_cells)
        {
          const unsigned int c = cell->active_cell_index();
          cells.push_back(c);
          own.insert(own.end(),
                     per_point.begin() + c * n_q,
                     per_point.begin() + (c + 1) * n_q);
        }
      const std::vector<unsigned int> all_indices =
        base::all_gather_concatenated(cells, communicator);
      const std::vector<T> all_values =
        base::all_gather_concatenated(own, communicator);
      std::vector<T> result(triangulation->n_active_cells() * n_q);
      for (unsigned int k = 0; k < all_indices.size(); ++k)
        std::copy(all_values.begin() + k * n_q,
                  all_values.begin() + (k + 1) * n_q,
                  result.begin() + all_indices[k] * n_q);
      return result;
    }


    template <int dim>
    std::vector<ContactPointHistory<dim>>
    WearRunover<dim>::all_contact_histories() const
    {
      return base::all_gather_concatenated(accepted.contact, communicator);
    }


    template <int dim>
    bool
    WearRunover<dim>::rezone_sheet()
    {
      dealii::TimerOutput::Scope timer(computing_timer, "rezoning");
      const dealii::QGauss<dim>  quadrature(2);
      const unsigned int         n_q = quadrature.size();

      // The old cells and quadrature points where they are now, with the
      // states relative to the current configuration.
      const std::vector<dealii::Tensor<2, 3>> deformation_gradients =
        all_cells(own_deformation_gradients());
      const std::vector<materials::PlasticState> accepted_states =
        all_cells(accepted.plastic);
      std::vector<materials::PlasticState> old_states;
      for (unsigned int i = 0; i < deformation_gradients.size(); ++i)
        old_states.push_back(
          relative_to_current(deformation_gradients[i], accepted_states[i]));
      // Where the vertices are now: each process knows those of its own
      // cells.
      std::vector<unsigned int>       moved;
      std::vector<dealii::Point<dim>> moved_to;
      for (const auto &cell : own_cells)
        for (const unsigned int v : cell->vertex_indices())
          {
            dealii::Point<dim> x = cell->vertex(v);
            for (unsigned int d = 0; d < dim; ++d)
              x[d] += accepted.solution[cell->vertex_dof_index(v, d)];
            moved.push_back(cell->vertex_index(v));
            moved_to.push_back(x);
          }
      moved    = base::all_gather_concatenated(moved, communicator);
      moved_to = base::all_gather_concatenated(moved_to, communicator);
      std::vector<dealii::Point<dim>> current_vertices(
        triangulation->n_vertices());
      for (unsigned int k = 0; k < moved.size(); ++k)
        current_vertices[moved[k]] = moved_to[k];
      std::vector<typename PeriodicCellLocator<dim>::CellVertices> old_cells;
      for (const auto &cell : triangulation->active_cell_iterators())
        {
          old_cells.emplace_back();
          for (const unsigned int v : cell->vertex_indices())
            old_cells.back()[v] = current_vertices[cell->vertex_index(v)];
        }

      // The top moves rigidly in x (dragged) and y (tied to the master);
      // in z (free in 3d) by its mean.
      std::vector<std::vector<unsigned int>> bottom_faces;
      dealii::Tensor<1, dim>                 shift;
      double                                 top_height = 0.0;
      unsigned int                           n_top      = 0;
      for (const auto &cell : triangulation->active_cell_iterators())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && face->boundary_id() == 2)
            {
              bottom_faces.emplace_back();
              for (const unsigned int v : face->vertex_indices())
                bottom_faces.back().push_back(face->vertex_index(v));
            }
          else if (face->at_boundary() && face->boundary_id() == 3)
            for (const unsigned int v : face->vertex_indices())
              {
                const unsigned int i = face->vertex_index(v);
                shift += current_vertices[i] - initial_vertices[i];
                top_height += current_vertices[i][1];
                ++n_top;
              }
      shift /= n_top;
      top_height /= n_top;

      const std::function<double(const dealii::Point<dim> &)> tool_height =
        [this](const dealii::Point<dim> &x) {
          return tool_surface->height(ToolSurface<dim>::surface_coordinates(x));
        };
      std::vector<dealii::Point<dim>> positions;
      try
        {
          positions = rezoned_vertex_positions(initial_vertices,
                                               current_vertices,
                                               bottom_faces,
                                               shift,
                                               top_height,
                                               period_x,
                                               period_z,
                                               tool_height);
        }
      catch (const std::runtime_error &)
        {
          return false;
        }
      for (const auto &cell : triangulation->active_cell_iterators())
        for (const unsigned int v : cell->vertex_indices())
          cell->vertex(v) = positions[cell->vertex_index(v)];
      sheet_rezoned = true;
      setup_reference_geometry();

      // The state at a new quadrature point: linear in the old cell that
      // holds it, through that cell's quadrature points (second order where
      // the state is smooth); eps_p kept within the values it is made of.
      const PeriodicCellLocator<dim> locator(old_cells, period_x, period_z);
      dealii::FEValues<dim>          fe_values(fe,
                                      quadrature,
                                      dealii::update_quadrature_points);
      // Each process locates its own cells' points; a point that lies in
      // no old cell stops the run on every process together.
      std::string lost_point;
      for (const auto &cell : own_cells)
        {
          if (!lost_point.empty())
            break;
          fe_values.reinit(cell);
          const unsigned int c = cell->active_cell_index();
          for (unsigned int q = 0; q < n_q; ++q)
            {
              std::pair<unsigned int, dealii::Point<dim>> located;
              try
                {
                  located = locator.locate(fe_values.quadrature_point(q));
                }
              catch (const std::exception &error)
                {
                  lost_point = error.what();
                  break;
                }
              const auto [old_cell, unit]      = located;
              const auto               weights = gauss_point_weights(unit);
              materials::PlasticState &state   = accepted.plastic[c * n_q + q];
              state.F_p                        = 0;
              state.eps_p                      = 0.0;
              double low = std::numeric_limits<double>::max(), high = 0.0;
              for (unsigned int k = 0; k < n_q; ++k)
                {
                  const auto &old = old_states[old_cell * n_q + k];
                  state.F_p += weights[k] * old.F_p;
                  state.eps_p += weights[k] * old.eps_p;
                  low  = std::min(low, old.eps_p);
                  high = std::max(high, old.eps_p);
                }
              state.eps_p = std::clamp(state.eps_p, low, high);
            }
        }
      if (dealii::Utilities::MPI::logical_or(!lost_point.empty(), communicator))
        throw std::runtime_error(lost_point.empty()
                                   ? "rezoning: a point of another process "
                                     "lies in no cell"
                                   : lost_point);

      // The contact history (stick traction, multiplier) from the nearest
      // old contact point; the slip of the next increment is measured from
      // the new point.
      const std::vector<ContactPointHistory<dim>> old_contact =
        all_contact_histories();
      std::vector<dealii::Point<dim>> old_contact_points;
      for (const auto &history : old_contact)
        old_contact_points.push_back(history.position);
      const PeriodicNearestPoint<dim> nearest_contact(old_contact_points,
                                                      period_x,
                                                      period_z);
      accepted.contact.resize(n_contact_points);
      unsigned int point = 0;
      for (const auto &face : contact_faces)
        for (const auto &X : face.reference_points)
          {
            accepted.contact[point] = old_contact[nearest_contact.nearest(X)];
            accepted.contact[point].position = X;
            ++point;
          }

      accepted.solution = 0;
      trial             = accepted;
      updated_plastic   = accepted.plastic;
      return true;
    }


    template <int dim>
    void
    WearRunover<dim>::add_value_at_contact_point(
      const ContactFace            &face,
      const unsigned int            q,
      const dealii::Vector<double> &u,
      dealii::Tensor<1, dim>       &value) const
    {
      for (unsigned int i = 0; i < face.dofs.size(); ++i)
        value[fe.system_to_component_index(i).first] +=
          face.shape[q][i] * u[face.dofs[i]];
    }


    template <int dim>
    dealii::Point<dim>
    WearRunover<dim>::contact_point_position(const ContactFace &face,
                                             const unsigned int q) const
    {
      dealii::Point<dim> x = face.reference_points[q];
      add_value_at_contact_point(face, q, trial.solution, x);
      return x;
    }


    template <int dim>
    void
    WearRunover<dim>::assemble(const double            force,
                               dealii::Vector<double> &rhs,
                               const bool              with_matrix)
    {
      dealii::TimerOutput::Scope timer(computing_timer, "assembly");
      const unsigned int         n_dofs = fe.n_dofs_per_cell();
      const unsigned int         n_q    = dealii::Utilities::pow(2, dim);

      if (with_matrix)
        {
          if (distributed())
            distributed_system->matrix = 0;
          else
            system_matrix = 0;
        }
      rhs.reinit(dof_handler.n_dofs());
      dealii::Vector<double> full_residual(dof_handler.n_dofs());

      // A matrix contribution: condensed into the process' tangent (on
      // several processes the rows of other processes' unknowns are sent to
      // them by compress()).
      auto add_to_tangent =
        [&](const dealii::FullMatrix<double>                   &K_cell,
            const dealii::Vector<double>                       &r_cell,
            const std::vector<dealii::types::global_dof_index> &dofs) {
          if (distributed())
            {
              newton_constraints->distribute_local_to_global(
                K_cell, dofs, distributed_system->matrix);
              newton_constraints->distribute_local_to_global(r_cell, dofs, rhs);
            }
          else
            newton_constraints->distribute_local_to_global(
              K_cell, r_cell, dofs, system_matrix, rhs);
        };
      // The cells in parallel (the element and the material are const and
      // keep no state), each into its own slot; their contributions are
      // then added one cell after the other in the order of the cells, so
      // the sums are those of a serial loop, bit for bit. A failure in a
      // cell (return map, det F <= 0) is rethrown after the loop. Ranges of
      // 8 cells, not a pipeline of small chunks that hands each result to
      // a copier (WorkStream): a 2d cell takes about a microsecond, and the
      // pipeline's synchronisation cost 6 % of the 2d study's wall time.
      cell_contributions.resize(own_cells.size());
      dealii::parallel::apply_to_subranges(
        0u,
        static_cast<unsigned int>(own_cells.size()),
        [&](const unsigned int begin, const unsigned int end) {
          dealii::Vector<double>               u_cell(n_dofs);
          std::vector<materials::PlasticState> old(n_q), updated;
          for (unsigned int c = begin; c < end; ++c)
            {
              const auto       &cell = own_cells[c];
              CellContribution &copy = cell_contributions[c];
              copy.failure           = nullptr;
              copy.dofs.resize(n_dofs);
              try
                {
                  cell->get_dof_indices(copy.dofs);
                  for (unsigned int i = 0; i < n_dofs; ++i)
                    u_cell[i] = trial.solution[copy.dofs[i]];
                  const unsigned int first = cell->active_cell_index() * n_q;
                  for (unsigned int q = 0; q < n_q; ++q)
                    old[q] = accepted.plastic[first + q];
                  element->cell_system(
                    cell_gradients[cell->active_cell_index()],
                    u_cell,
                    old,
                    updated,
                    copy.r_cell,
                    with_matrix ? &copy.K_cell : nullptr);
                  for (unsigned int q = 0; q < n_q; ++q)
                    updated_plastic[first + q] = updated[q];
                }
              catch (...)
                {
                  copy.failure = std::current_exception();
                }
            }
        },
        8);
      std::exception_ptr failure;
      for (const CellContribution &copy : cell_contributions)
        if (copy.failure)
          {
            failure = copy.failure;
            break;
          }
      if (!failure)
        for (const CellContribution &copy : cell_contributions)
          {
            for (unsigned int i = 0; i < n_dofs; ++i)
              full_residual[copy.dofs[i]] += copy.r_cell[i];
            if (with_matrix)
              add_to_tangent(copy.K_cell, copy.r_cell, copy.dofs);
            else
              newton_constraints->distribute_local_to_global(copy.r_cell,
                                                             copy.dofs,
                                                             rhs);
          }
      // A failure anywhere fails the assembly on every process. The
      // distributed matrix sends what it holds for other processes first,
      // so that nothing of this assembly stays behind for the next one.
      auto fail_together = [&](const bool failed_here) {
        const bool failed =
          dealii::Utilities::MPI::logical_or(failed_here, communicator);
        if (failed && distributed() && with_matrix)
          distributed_system->matrix.compress(dealii::VectorOperation::add);
        return failed;
      };
      if (fail_together(static_cast<bool>(failure)))
        {
          if (failure)
            std::rethrow_exception(failure);
          throw std::runtime_error("the assembly failed on another process");
        }

      // The contact points are independent of each other: their responses
      // (a closest-point projection each) in parallel, then their
      // contributions in the order of the points.
      std::vector<dealii::Point<dim>> positions;
      positions.reserve(n_contact_points);
      for (const auto &face : contact_faces)
        for (unsigned int q = 0; q < face.JxW.size(); ++q)
          positions.push_back(contact_point_position(face, q));
      std::vector<std::exception_ptr> point_failure(n_contact_points);
      dealii::parallel::apply_to_subranges(
        0u,
        n_contact_points,
        [&](const unsigned int begin, const unsigned int end) {
          for (unsigned int p = begin; p < end; ++p)
            try
              {
                ContactPointHistory<dim> history = accepted.contact[p];
                history.multiplier               = trial.contact[p].multiplier;
                responses[p] = contact->evaluate(positions[p], history);
              }
            catch (...)
              {
                point_failure[p] = std::current_exception();
              }
        },
        16);
      const auto first_failure =
        std::find_if(point_failure.begin(),
                     point_failure.end(),
                     [](const std::exception_ptr &e) { return bool(e); });
      if (fail_together(first_failure != point_failure.end()))
        {
          if (first_failure != point_failure.end())
            std::rethrow_exception(*first_failure);
          throw std::runtime_error("a contact point failed on another process");
        }

      dealii::Vector<double>     r_cell;
      dealii::FullMatrix<double> K_cell;
      contact_force      = 0;
      unsigned int point = 0;
      for (const auto &face : contact_faces)
        {
          const unsigned int n = face.dofs.size();
          r_cell.reinit(n);
          K_cell.reinit(n, n);
          for (unsigned int q = 0; q < face.JxW.size(); ++q, ++point)
            {
              const ContactPointResponse<dim> &response = responses[point];
              if (!response.active)
                continue;
              contact_force += response.traction * face.JxW[q];
              for (unsigned int i = 0; i < n; ++i)
                {
                  const unsigned int ci = fe.system_to_component_index(i).first;
                  r_cell[i] -=
                    face.shape[q][i] * response.traction[ci] * face.JxW[q];
                  if (with_matrix)
                    for (unsigned int j = 0; j < n; ++j)
                      {
                        const unsigned int cj =
                          fe.system_to_component_index(j).first;
                        K_cell(i, j) -= face.shape[q][i] * face.shape[q][j] *
                                        response.traction_derivative[ci][cj] *
                                        face.JxW[q];
                      }
                }
            }
          for (unsigned int i = 0; i < n; ++i)
            full_residual[face.dofs[i]] += r_cell[i];
          if (with_matrix)
            add_to_tangent(K_cell, r_cell, face.dofs);
          else
            newton_constraints->distribute_local_to_global(r_cell,
                                                           face.dofs,
                                                           rhs);
        }
      if (distributed())
        {
          if (with_matrix)
            distributed_system->matrix.compress(dealii::VectorOperation::add);
          for (dealii::Vector<double> *v : {&rhs, &full_residual})
            dealii::Utilities::MPI::sum<double>(dealii::make_array_view(*v),
                                                communicator,
                                                dealii::make_array_view(*v));
          contact_force =
            dealii::Utilities::MPI::sum(contact_force, communicator);
        }

      // F_ext presses down on the master: r = ... - f_ext = ... + force.
      if (!master_fixed)
        rhs[master_dof] += force;
      full_residual[master_dof] += force;

      top_reaction_x = 0.0;
      for (const auto dof : top_x_dofs)
        top_reaction_x += full_residual[dof];
    }


    template <int dim>
    void
    WearRunover<dim>::add_tributary_offsets(
      const typename dealii::DoFHandler<dim>::face_iterator &bottom_face,
      ContactFace                                           &face) const
    {
      // The face is an axis-parallel rectangle [X_min, X_max] (x) [Z_min,
      // Z_max] at the bottom of the sheet. Along each of its directions the
      // 1d Gauss points, sorted, own the intervals between the cumulative
      // sums of their weights.
      const dealii::QGauss<1> gauss(parameters.contact_points);
      std::vector<double>     cuts = {0.0};
      for (unsigned int k = 0; k < gauss.size(); ++k)
        cuts.push_back(cuts.back() + gauss.weight(k));
      const unsigned int          samples = 8;
      std::array<unsigned int, 2> axes    = {{0, dim - 1}};
      for (unsigned int q = 0; q < face.reference_points.size(); ++q)
        {
          // The interval of the Gauss point along each face direction.
          std::array<std::pair<double, double>, 2> interval = {
            {{0.0, 0.0}, {0.0, 0.0}}};
          for (unsigned int d = 0; d < dim - 1; ++d)
            {
              const unsigned int axis = axes[d];
              double lo = std::numeric_limits<double>::max(), hi = -lo;
              for (const unsigned int v : bottom_face->vertex_indices())
                {
                  lo = std::min(lo, bottom_face->vertex(v)[axis]);
                  hi = std::max(hi, bottom_face->vertex(v)[axis]);
                }
              const double X = face.reference_points[q][axis];
              unsigned int k = 0;
              for (unsigned int j = 1; j < gauss.size(); ++j)
                if (std::abs(lo + gauss.point(j)[0] * (hi - lo) - X) <
                    std::abs(lo + gauss.point(k)[0] * (hi - lo) - X))
                  k = j;
              interval[d] = {lo + cuts[k] * (hi - lo) - X,
                             lo + cuts[k + 1] * (hi - lo) - X};
            }
          std::vector<dealii::Tensor<1, dim>> offsets;
          const unsigned int                  n_z = dim == 3 ? samples : 1;
          for (unsigned int a = 0; a < samples; ++a)
            for (unsigned int b = 0; b < n_z; ++b)
              {
                dealii::Tensor<1, dim> offset;
                offset[0] = interval[0].first +
                            (a + 0.5) / samples *
                              (interval[0].second - interval[0].first);
                if (dim == 3)
                  offset[dim - 1] =
                    interval[1].first +
                    (b + 0.5) / n_z * (interval[1].second - interval[1].first);
                offsets.push_back(offset);
              }
          face.tributary_offsets.push_back(offsets);
        }
    }


    template <int dim>
    bool
    WearRunover<dim>::solve_with_tool(const double  force,
                                      const bool    fix_master,
                                      unsigned int &newton_iterations)
    {
      if (!elastic_tool)
        return solve(force, fix_master, newton_iterations);
      // The sheet against the surface deflected by delta, then the tool
      // under the sheet's contact forces, in turn (Dirichlet-Neumann), with
      // Aitken's relaxation of the deflection (Kuettler & Wall 2008), until
      // delta changes by less than the coupling tolerance. The tool is
      // linear and factorised once, so each tool solve is two triangular
      // solves; the sheet's Newton iteration restarts from its last
      // solution.
      const double tolerance =
        parameters.tool_model.coupling_tolerance * parameters.element_size;
      std::vector<double> delta      = accepted_deflection, residual, previous;
      double              relaxation = 1.0;
      std::vector<double> solved     = accepted_deflection;
      for (unsigned int k = 0;
           k < parameters.tool_model.max_coupling_iterations;
           ++k)
        {
          tool_surface->set_deflection(delta);
          // Under force control the sheet follows the tool's mean sinking as
          // a whole; moving it along keeps its contact points closed at the
          // start of Newton's iteration (open, they leave the floating sheet
          // without stiffness).
          if (!fix_master)
            {
              double mean_change = 0.0;
              for (unsigned int i = 0; i < delta.size(); ++i)
                mean_change += (delta[i] - solved[i]) / delta.size();
              for (dealii::types::global_dof_index d = 0;
                   d < dof_handler.n_dofs();
                   ++d)
                if (is_y_dof[d])
                  trial.solution[d] += mean_change;
            }
          solved = delta;
          if (!solve(force, fix_master, newton_iterations))
            break;
          std::array<std::vector<double>, dim> forces;
          for (auto &f : forces)
            f.assign(tool_surface->n_grid_nodes(), 0.0);
          // The tool carries the opposite of the sheet's tractions, of the
          // cut-out and of its periodic images (the sheet is periodic with
          // lambda and covers the whole 3 lambda of the tool, which is
          // periodic with 3 lambda).
          unsigned int point = 0;
          for (const auto &face : contact_faces)
            for (unsigned int q = 0; q < face.JxW.size(); ++q, ++point)
              if (responses[point].active)
                {
                  const auto  &offsets = face.tributary_offsets[q];
                  const double share   = face.JxW[q] / offsets.size();
                  for (const auto &offset : offsets)
                    for (unsigned int image = 0; image < 3; ++image)
                      {
                        auto xi = responses[point].surface_point;
                        xi[0] = std::fmod(xi[0] + offset[0] + image * period_x,
                                          3.0 * period_x);
                        if (dim == 3)
                          xi[dim - 2] += offset[dim - 1];
                        for (const auto &[node, weight] :
                             tool_surface->deposit_weights(xi))
                          for (unsigned int c = 0; c < dim; ++c)
                            forces[c][node] +=
                              weight * (-responses[point].traction[c] * share);
                      }
                }
          const std::vector<double> response = elastic_tool->deflection(forces);

          residual.resize(delta.size());
          double change = 0.0;
          for (unsigned int i = 0; i < delta.size(); ++i)
            {
              residual[i] = response[i] - delta[i];
              change      = std::max(change, std::abs(residual[i]));
            }
          if (change <= tolerance)
            {
              trial_deflection = delta;
              return true;
            }
          if (!previous.empty())
            {
              double numerator = 0.0, denominator = 0.0;
              for (unsigned int i = 0; i < delta.size(); ++i)
                {
                  const double d = residual[i] - previous[i];
                  numerator += previous[i] * d;
                  denominator += d * d;
                }
              if (denominator > 0.0)
                relaxation = -relaxation * numerator / denominator;
            }
          for (unsigned int i = 0; i < delta.size(); ++i)
            delta[i] += relaxation * residual[i];
          previous = residual;
        }
      tool_surface->set_deflection(accepted_deflection);
      return false;
    }


    template <int dim>
    double
    WearRunover<dim>::contact_step_limit(const dealii::Vector<double> &update,
                                         const double penetration) const
    {
      double       limit = 1.0;
      unsigned int point = 0;
      for (const auto &face : contact_faces)
        for (unsigned int q = 0; q < face.JxW.size(); ++q, ++point)
          {
            const ContactPointResponse<dim> &response = responses[point];
            if (response.active && !response.slipping)
              continue;
            dealii::Tensor<1, dim> displacement;
            add_value_at_contact_point(face, q, update, displacement);
            if (response.active)
              {
                limit =
                  std::min(limit,
                           contact->stick_step(response,
                                               accepted.contact[point],
                                               contact_point_position(face, q),
                                               displacement));
                continue;
              }
            const double gap_change = response.normal * displacement;
            if (response.gap + gap_change < -penetration)
              limit = std::min(limit,
                               std::max(0.0, response.gap + penetration) /
                                 -gap_change);
          }
      return dealii::Utilities::MPI::min(limit, communicator);
    }


    template <int dim>
    bool
    WearRunover<dim>::solve(const double  force,
                            const bool    fix_master,
                            unsigned int &newton_iterations)
    {
      newton_constraints =
        fix_master ? &closing_constraints : &force_control_constraints;
      master_fixed           = fix_master;
      const double tolerance = parameters.force_tolerance * applied_force;
      dealii::Vector<double> rhs, update(dof_handler.n_dofs());
      const double           max_penetration =
        parameters.penetration_tolerance * parameters.element_size;
      const unsigned int max_halvings = 5;
      // Uzawa rounds before the last need not converge Newton to the
      // tolerance: once the residual is below this (Newton is then in its
      // quadratic phase, the gaps known to far below the penetration
      // tolerance) and a point penetrates too far, the multipliers are
      // updated at once. The last round always converges to the tolerance.
      // On the worn 0 deg sinusoid (later passovers, where most increments
      // need a second round) this saves 13 % of the Newton iterations and
      // leaves the results unchanged.
      const double inexact_round_residual = 1e-3 * applied_force;
      auto         too_deep               = [&]() {
        double deepest = 0.0;
        for (const auto &response : responses)
          if (response.active)
            deepest = std::max(deepest, -response.gap);
        return dealii::Utilities::MPI::max(deepest, communicator) >
               max_penetration;
      };
      try
        {
          for (unsigned int uzawa = 0; uzawa < parameters.max_uzawa_iterations;
               ++uzawa)
            {
              bool round_done = false;
              assemble(force, rhs, true);
              double     norm = rhs.l2_norm(), previous_norm = 0.0;
              const bool last_round =
                uzawa + 1 == parameters.max_uzawa_iterations;
              for (unsigned int it = 0; std::isfinite(norm); ++it)
                {
                  if (norm <= tolerance ||
                      (!last_round && norm <= inexact_round_residual &&
                       too_deep()))
                    {
                      round_done = true;
                      break;
                    }
                  if (it == parameters.max_newton_iterations)
                    break;
                  {
                    dealii::TimerOutput::Scope timer(computing_timer, "solve");
                    // An inexact Newton step for the iterative solver: once
                    // the residual falls quadratically (r = C r_prev^2), the
                    // linear residual need only be small against the next
                    // one (see solid::inexact_newton_tolerance).
                    std::array<solid::NewtonBlock, 2> blocks;
                    blocks[0].residual  = norm;
                    blocks[0].rate      = previous_norm > 0.0
                                            ? norm / (previous_norm * previous_norm)
                                            : 0.0;
                    blocks[0].threshold = tolerance;
                    const double linear_tolerance =
                      solid::inexact_newton_tolerance(
                        parameters.gmres_tolerance, norm, blocks);
                    if (distributed())
                      {
                        for (const auto i : locally_owned_dofs)
                          distributed_system->rhs[i] = rhs[i];
                        distributed_system->rhs.compress(
                          dealii::VectorOperation::insert);
                        tangent_solver->solve(distributed_system->matrix,
                                              distributed_system->update,
                                              distributed_system->rhs,
                                              linear_tolerance);
                        // Every process continues with the whole update.
                        update = distributed_system->update;
                      }
                    else
                      tangent_solver->solve(system_matrix,
                                            update,
                                            rhs,
                                            linear_tolerance);
                  }
                  previous_norm = norm;
                  update *= -1.0;
                  newton_constraints->distribute(update);
                  ++newton_iterations;
                  // Backtracking line search on the residual norm: contact
                  // status, stick/slip and plastic loading switch inside a
                  // Newton step, and a full step can then overshoot. The
                  // first trial step ends where the first open contact
                  // point touches the tool: the tangent knows nothing of
                  // points that are still open, so a longer step drives them
                  // deep into the tool. Likewise it ends where a slipping
                  // point would stick: the slip tangent has no stiffness
                  // along the slip, and a longer step jumps over the stick
                  // cone (nanometres wide) into the reverse slip (16 % fewer
                  // Newton iterations in the first 2d passovers, 4 % over
                  // the whole 2d study). The first trial assembles the
                  // tangent as well (it is usually taken); shorter ones
                  // assemble the residual only.
                  const dealii::Vector<double> start = trial.solution;
                  double step = contact_step_limit(update, max_penetration);
                  for (unsigned int halving = 0;; ++halving)
                    {
                      trial.solution = start;
                      trial.solution.add(step, update);
                      double trial_norm =
                        std::numeric_limits<double>::infinity();
                      try
                        {
                          assemble(force, rhs, halving == 0);
                          trial_norm = rhs.l2_norm();
                        }
                      catch (const std::exception &)
                        {
                          if (halving == max_halvings)
                            throw;
                        }
                      if (trial_norm < (1.0 - 1e-4 * step) * norm ||
                          halving == max_halvings)
                        {
                          if (halving > 0 && std::isfinite(trial_norm))
                            assemble(force, rhs, true);
                          norm = trial_norm;
                          break;
                        }
                      step *= 0.5;
                    }
                }
              if (!round_done)
                return false;
              // Augmented Lagrangian: take the pressures as the new
              // multipliers where a point penetrates too far.
              if (!too_deep())
                return true;
              for (unsigned int p = 0; p < n_contact_points; ++p)
                trial.contact[p].multiplier = responses[p].pressure;
            }
          return false;
        }
      catch (const std::exception &)
        {
          // A failed return map, det F <= 0, a failed projection on the
          // tool or a singular tangent (no contact left): cut back.
          return false;
        }
    }


    template <int dim>
    void
    WearRunover<dim>::accept_increment(std::vector<double> &nodal_volume,
                                       double              &volume,
                                       PassoverResult      &result)
    {
      const double K     = parameters.wear_coefficient;
      const double K_p   = parameters.friction.coefficient * K;
      unsigned int point = 0;
      // The mean slip of the contact surface, for the global check
      // F_T . s of the worn volume.
      dealii::Tensor<1, dim> mean_slip;
      double                 contact_area = 0.0;
      for (const auto &face : contact_faces)
        for (unsigned int q = 0; q < face.JxW.size(); ++q, ++point)
          {
            const ContactPointResponse<dim> &response = responses[point];
            ContactPointHistory<dim>        &history  = trial.contact[point];
            if (response.active)
              {
                // Friction dissipates -t_T . s per reference area of the
                // sheet (t_T opposes the sheet's slip s).
                const double dissipation =
                  -(response.tangential_traction * response.slip) * face.JxW[q];
                const double sliding =
                  response.pressure * response.slip.norm() * face.JxW[q];
                const double worn =
                  parameters.archard_law == ArchardLaw::dissipation
                    ? K * dissipation
                    : K_p * sliding;
                volume += worn;
                tool_surface->deposit(response.surface_point,
                                      worn,
                                      nodal_volume);
                history.tangential_traction = response.tangential_traction;
                history.multiplier          = response.pressure;
                mean_slip += response.slip * face.JxW[q];
                contact_area += face.JxW[q];
              }
            else
              {
                history.tangential_traction = 0;
                history.multiplier          = 0.0;
              }
            history.position = contact_point_position(face, q);
          }
      mean_slip    = dealii::Utilities::MPI::sum(mean_slip, communicator);
      contact_area = dealii::Utilities::MPI::sum(contact_area, communicator);
      if (contact_area > 0.0)
        {
          mean_slip /= contact_area;
          double F_T_s = top_reaction_x * mean_slip[0];
          if (dim == 3)
            F_T_s += -contact_force[dim - 1] * mean_slip[dim - 1];
          result.drag_work += F_T_s;
          result.normal_sliding += contact_force[1] * mean_slip.norm();
        }
      trial.plastic = updated_plastic;
      accepted      = trial;
      if (elastic_tool)
        accepted_deflection = trial_deflection;
    }


    template <int dim>
    double
    WearRunover<dim>::periodicity_mismatch() const
    {
      double mismatch = 0.0;
      for (const auto &[slave, master] : periodic_pairs)
        mismatch = std::max(mismatch,
                            std::abs(accepted.solution[slave] -
                                     accepted.solution[master]));
      return mismatch;
    }


    template <int dim>
    std::vector<double>
    WearRunover<dim>::contact_pressures() const
    {
      std::vector<double> pressures;
      for (const auto &point : accepted.contact)
        pressures.push_back(point.multiplier);
      return pressures;
    }


    template <int dim>
    PassoverResult
    WearRunover<dim>::run_passover(const unsigned int   passover,
                                   const double         cycles,
                                   std::vector<double> &nodal_volume,
                                   std::ostream        &csv)
    {
      PassoverResult result;
      result.passover      = passover;
      result.cycles_before = cycles;
      reset_sheet();
      if (elastic_tool)
        {
          // A new sheet: the tool is unloaded.
          accepted_deflection.assign(tool_surface->n_grid_nodes(), 0.0);
          tool_surface->set_deflection(accepted_deflection);
        }
      nodal_volume.assign(tool_surface->n_grid_nodes(), 0.0);
      double volume = 0.0;

      csv << "stage,drag,time,F_x,F_y" << (dim == 3 ? ",F_z" : "")
          << ",F_x_reaction,newton,active_points,slipping_points,"
             "max_penetration\n";
      csv << std::setprecision(10);

      double drag = 0.0;
      // The drag at the last rezone of the sheet: the top's u_x is measured
      // from there.
      double rezoned_at = 0.0;
      // The last accepted drag increment, for the predictor.
      double                 previous_drag_step = 0.0;
      dealii::Vector<double> previous_drag_update(dof_handler.n_dofs());
      // Per drag increment: drag, F_x/F_y, F_z/F_y, reaction F_x / F_y,
      // F_x / (A k_f).
      std::vector<std::array<double, 5>> drag_rows;
      const dealii::Timer                progress_clock;
      double                             last_progress = 0.0;
      const double k_f      = parameters.friction.shear_yield_strength;
      auto         drag_row = [&]() {
        const double F_N = contact_force[1];
        return std::array<double, 5>{
          {drag,
           -contact_force[0] / F_N,
           dim == 3 ? -contact_force[dim - 1] / F_N : 0.0,
           top_reaction_x / F_N,
           k_f > 0.0 ? -contact_force[0] / (area * k_f) : 0.0}};
      };
      auto record = [&](const std::string &stage, const unsigned int newton) {
        unsigned int active = 0, slipping = 0;
        double       deepest = 0.0;
        for (const auto &response : responses)
          if (response.active)
            {
              ++active;
              slipping += response.slipping ? 1 : 0;
              deepest = std::max(deepest, -response.gap);
            }
        active   = dealii::Utilities::MPI::sum(active, communicator);
        slipping = dealii::Utilities::MPI::sum(slipping, communicator);
        deepest  = dealii::Utilities::MPI::max(deepest, communicator);
        result.max_penetration = std::max(result.max_penetration, deepest);
        csv << stage << ',' << drag << ',' << drag / parameters.drag_velocity
            << ',' << -contact_force[0] << ',' << contact_force[1];
        if (dim == 3)
          csv << ',' << -contact_force[dim - 1];
        csv << ',' << top_reaction_x << ',' << newton << ',' << active << ','
            << slipping << ',' << deepest << '\n';
        if (stage == "drag")
          {
            drag_rows.push_back(drag_row());
            // A progress line every 10 s of a long passover (3d cut-outs
            // take minutes per passover).
            if (parameters.print_timing &&
                progress_clock.wall_time() >= last_progress + 10.0)
              {
                last_progress      = progress_clock.wall_time();
                const double total = parameters.drag_periods * period_x;
                const double eta =
                  drag > 0.0 ? last_progress * (total - drag) / drag : 0.0;
                std::cout << "  passover " << passover << ": drag "
                          << std::setprecision(3) << drag << " of " << total
                          << " mm, " << result.increments << " increments, "
                          << result.newton_iterations
                          << " Newton, mu_x now = " << std::setprecision(4)
                          << drag_rows.back()[1] << ", ETA of the passover "
                          << std::setprecision(3) << eta << " s" << std::endl;
                csv.flush();
              }
          }
      };

      // An increment of one stage from the accepted state: @p prepare sets
      // the prescribed values of the trial solution for the load value.
      auto increment = [&](const double                       value,
                           const std::function<void(double)> &prepare,
                           const bool                         fix_master,
                           const double                       applied) {
        trial = accepted;
        prepare(value);
        unsigned int newton = 0;
        const bool   ok     = solve_with_tool(applied, fix_master, newton);
        result.newton_iterations += newton;
        return std::make_pair(ok, newton);
      };
      auto advance = [&](const std::string                   &stage,
                         double                              &current,
                         const double                         target,
                         const double                         nominal,
                         const std::function<void(double)>   &prepare,
                         const bool                           fix_master,
                         const std::function<double(double)> &applied) {
        double       step = nominal;
        unsigned int cuts = 0;
        while (current < target - 1e-12 * nominal)
          {
            // Collective: the processes stop at the same increment.
            if (const int signal = dealii::Utilities::MPI::max(
                  base::InterruptHandler::received(), communicator))
              throw PassoverInterrupted{signal};
            const double value = std::min(current + step, target);
            const auto [ok, newton] =
              increment(value, prepare, fix_master, applied(value));
            if (!ok)
              {
                if (++cuts > parameters.max_cutbacks)
                  throw std::runtime_error(
                    "passover " + std::to_string(passover) + ", " + stage +
                    ": no convergence after " +
                    std::to_string(parameters.max_cutbacks) +
                    " cut-backs of the increment (at " + std::to_string(value) +
                    ")");
                ++result.cutbacks;
                step *= 0.5;
                continue;
              }
            if (stage == "drag")
              {
                previous_drag_update = trial.solution;
                previous_drag_update -= accepted.solution;
                previous_drag_step = value - current;
              }
            accept_increment(nodal_volume, volume, result);
            current = value;
            ++result.increments;
            if (stage == "drag")
              drag = current;
            record(stage, newton);
            if (stage == "drag" && parameters.sheet_vtu_every > 0 &&
                result.increments % parameters.sheet_vtu_every == 0)
              write_sheet_vtu(
                "sheet-" + dealii::Utilities::int_to_string(passover, 4) + "-" +
                dealii::Utilities::int_to_string(result.increments, 4));
            if (stage == "drag" && parameters.rezoning_strain > 0.0 &&
                largest_strain() > parameters.rezoning_strain && rezone_sheet())
              {
                ++result.rezones;
                rezoned_at = current;
                // The secant predictor knows the old mesh only.
                previous_drag_step = 0.0;
              }
            if (cuts == 0)
              step = std::min(nominal, 2.0 * step);
            cuts = 0;
          }
      };

      // 1. close the contact: the top moves down by the closing
      //    displacement.
      double closing = 0.0;
      advance(
        "close",
        closing,
        parameters.closing_displacement,
        parameters.closing_displacement,
        [&](const double value) {
          trial.solution[master_dof] = -value;
          solution_constraints.distribute(trial.solution);
        },
        true,
        [](double) { return 0.0; });
      const double closing_force = contact_force[1];

      // 2. F_ext on the master unknown, from the force the closing left.
      double load = 0.0;
      advance(
        "load",
        load,
        1.0,
        1.0 / parameters.load_increments,
        [&](double) {},
        false,
        [&](const double value) {
          return closing_force + value * (applied_force - closing_force);
        });

      drag_rows.push_back(drag_row());

      // 3. drag: the top moves in x; the predictor moves the whole sheet
      //    with it.
      double       dragged  = 0.0;
      const double distance = parameters.drag_periods * period_x;

      advance(
        "drag",
        dragged,
        distance,
        parameters.drag_increment * parameters.element_size,
        [&](const double value) {
          // Predictor: in steady sliding the sheet's state moves along
          // with the drag, so the previous drag increment extrapolated
          // (secant) is close; the first drag increment moves the sheet
          // rigidly with the top.
          const double step = value - dragged;
          if (previous_drag_step > 0.0)
            trial.solution.add(step / previous_drag_step, previous_drag_update);
          else
            for (dealii::types::global_dof_index d = 0;
                 d < dof_handler.n_dofs();
                 ++d)
              if (is_x_dof[d])
                trial.solution[d] += step;
          for (const auto dof : top_x_dofs)
            trial.solution[dof] = value - rezoned_at;
          solution_constraints.distribute(trial.solution);
        },
        false,
        [&](double) { return applied_force; });

      // (3.18), (3.22): averages over the window, trapezoidal in the drag.
      const double from = parameters.average_from * period_x - 1e-9 * period_x;
      const double to   = parameters.average_to * period_x + 1e-9 * period_x;
      std::array<double, 4> sums    = {{0.0, 0.0, 0.0, 0.0}};
      double                covered = 0.0;
      for (unsigned int k = 1; k < drag_rows.size(); ++k)
        {
          const auto &a = drag_rows[k - 1], &b = drag_rows[k];
          if (a[0] < from || b[0] > to)
            continue;
          const double w = b[0] - a[0];
          covered += w;
          for (unsigned int c = 0; c < 4; ++c)
            sums[c] += 0.5 * (a[c + 1] + b[c + 1]) * w;
        }
      if (covered <= 0.0)
        throw std::runtime_error(
          "the averaging window holds no drag increment");
      result.mu_x            = sums[0] / covered;
      result.mu_z            = sums[1] / covered;
      result.mu_x_reaction   = sums[2] / covered;
      result.friction_factor = sums[3] / covered;
      result.mu_res          = std::hypot(result.mu_x, result.mu_z);
      result.alpha_res =
        std::atan2(result.mu_z, result.mu_x) * 180.0 / 3.14159265358979323846;

      // Each process wore the tool at its own contact points.
      volume = dealii::Utilities::MPI::sum(volume, communicator);
      dealii::Utilities::MPI::sum<double>(dealii::make_array_view(nodal_volume),
                                          communicator,
                                          dealii::make_array_view(
                                            nodal_volume));
      result.volume_per_cycle = volume;
      double grid_volume      = 0.0;
      for (const double v : nodal_volume)
        grid_volume += v;
      result.grid_volume_per_cycle = grid_volume;
      return result;
    }


    template <int dim>
    std::vector<dealii::Tensor<2, 3>>
    WearRunover<dim>::own_deformation_gradients() const
    {
      const unsigned int                n_q = dealii::Utilities::pow(2, dim);
      std::vector<dealii::Tensor<2, 3>> F(triangulation->n_active_cells() *
                                          n_q);
      std::vector<dealii::types::global_dof_index> dofs(fe.n_dofs_per_cell());
      dealii::Vector<double>                       u_cell(fe.n_dofs_per_cell());
      for (const auto &cell : own_cells)
        {
          const unsigned int c         = cell->active_cell_index();
          const auto        &gradients = cell_gradients[c];
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            u_cell[i] = accepted.solution[dofs[i]];
          for (unsigned int q = 0; q < n_q; ++q)
            F[c * n_q + q] =
              element->modified_deformation_gradient(gradients, u_cell, q);
        }
      return F;
    }


    template <int dim>
    void
    WearRunover<dim>::write_sheet_vtu(const std::string &name) const
    {
      const unsigned int     n_q = dealii::Utilities::pow(2, dim);
      dealii::Vector<double> von_mises(triangulation->n_active_cells()),
        plastic_strain(triangulation->n_active_cells());
      const std::vector<dealii::Tensor<2, 3>> deformation_gradients =
        own_deformation_gradients();
      for (const auto &cell : own_cells)
        for (unsigned int q = 0, c = cell->active_cell_index(); q < n_q; ++q)
          {
            const auto                 &state = accepted.plastic[c * n_q + q];
            const dealii::Tensor<2, 3> &F = deformation_gradients[c * n_q + q];
            const dealii::Tensor<2, 3>  sigma =
              material->piola_stress(F, state) * transpose(F) / determinant(F);
            const dealii::Tensor<2, 3> s =
              sigma -
              trace(sigma) / 3.0 *
                dealii::Tensor<2, 3>(dealii::unit_symmetric_tensor<3>());
            von_mises[c] += std::sqrt(1.5 * scalar_product(s, s)) / n_q;
            plastic_strain[c] += state.eps_p / n_q;
          }
      dealii::DataOut<dim> data_out;
      data_out.attach_dof_handler(dof_handler);
      std::vector<
        dealii::DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          dim,
          dealii::DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(accepted.solution,
                               std::vector<std::string>(dim, "displacement"),
                               dealii::DataOut<dim>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(von_mises, "von_Mises");
      data_out.add_data_vector(plastic_strain, "plastic_strain");
      // Each process' cells; on several processes into one file by MPI I/O.
      data_out.build_patches();
      const std::string file =
        parameters.output_directory + "/" + name + ".vtu";
      if (distributed())
        data_out.write_vtu_in_parallel(file, communicator);
      else
        {
          std::ofstream out(file);
          data_out.write_vtu(out);
        }
    }


    template <int dim>
    void
    WearRunover<dim>::write_tool(const unsigned int passover) const
    {
      if (!is_root())
        return;
      const std::string stem = parameters.output_directory + "/tool-" +
                               dealii::Utilities::int_to_string(passover, 4);
      std::ofstream csv(stem + ".csv");
      csv << std::setprecision(12) << "x," << (dim == 3 ? "z," : "")
          << "height,wear_depth\n";
      const unsigned int n = tool_surface->n_grid_nodes();
      for (unsigned int i = 0; i < n; ++i)
        {
          const auto xi = tool_surface->grid_node(i);
          csv << xi[0] << ',';
          if (dim == 3)
            csv << xi[dim - 2] << ',';
          csv << tool_surface->height(xi) << ','
              << tool_surface->wear_depth()[i] << '\n';
        }

      // The tool surface as a VTU: points (x, h, z), lines (2d) or quads
      // (3d) of the wear grid, with the height and the wear depth.
      const unsigned int n_z =
        dim == 3 ? static_cast<unsigned int>(std::lround(
                     period_z / (tool_surface->grid_node(1)[dim - 2] -
                                 tool_surface->grid_node(0)[dim - 2])))
                 : 1;
      const unsigned int                       n_x = n / n_z;
      std::vector<std::array<unsigned int, 4>> cells;
      for (unsigned int ix = 0; ix + 1 < n_x; ++ix)
        for (unsigned int iz = 0; iz < (dim == 3 ? n_z - 1 : 1); ++iz)
          cells.push_back({{ix * n_z + iz,
                            (ix + 1) * n_z + iz,
                            (ix + 1) * n_z + iz + 1,
                            ix * n_z + iz + 1}});
      std::ofstream vtu(stem + ".vtu");
      vtu
        << std::setprecision(12)
        << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
           "version=\"0.1\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
        << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\""
        << cells.size()
        << "\">\n<Points>\n<DataArray type=\"Float64\" "
           "NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (unsigned int i = 0; i < n; ++i)
        {
          const auto p = tool_surface->point(tool_surface->grid_node(i));
          vtu << p[0] << ' ' << p[1] << ' ' << (dim == 3 ? p[dim - 1] : 0.0)
              << '\n';
        }
      vtu << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" "
             "Name=\"connectivity\" format=\"ascii\">\n";
      for (const auto &c : cells)
        {
          if (dim == 3)
            vtu << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3] << '\n';
          else
            vtu << c[0] << ' ' << c[1] << '\n';
        }
      vtu << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
             "format=\"ascii\">\n";
      for (unsigned int k = 0; k < cells.size(); ++k)
        vtu << (k + 1) * (dim == 3 ? 4 : 2) << '\n';
      vtu << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
             "format=\"ascii\">\n";
      for (unsigned int k = 0; k < cells.size(); ++k)
        vtu << (dim == 3 ? 9 : 3) << '\n';
      vtu << "</DataArray>\n</Cells>\n<PointData Scalars=\"wear_depth\">\n"
             "<DataArray type=\"Float64\" Name=\"wear_depth\" "
             "format=\"ascii\">\n";
      for (const double w : tool_surface->wear_depth())
        vtu << w << '\n';
      vtu << "</DataArray>\n<DataArray type=\"Float64\" Name=\"height\" "
             "format=\"ascii\">\n";
      for (unsigned int i = 0; i < n; ++i)
        vtu << tool_surface->height(tool_surface->grid_node(i)) << '\n';
      vtu << "</DataArray>\n</PointData>\n</Piece>\n</UnstructuredGrid>\n"
             "</VTKFile>\n";
    }


    namespace
    {
      constexpr std::uint64_t restart_magic = 0x5355524657524e02ULL;

      void
      write_wear_history(const std::string                 &file,
                         const std::vector<PassoverResult> &results)
      {
        std::ofstream out(file);
        out << std::setprecision(10)
            << "passover,cycles,upscaling,mu_x,mu_z,mu_res,alpha_res,m,"
               "mu_x_reaction,max_depth_per_cycle,max_wear_depth,"
               "worn_volume_per_cycle,increments,newton,cutbacks,rezones\n";
        for (const auto &r : results)
          out << r.passover << ',' << r.cycles_before + r.upscaling << ','
              << r.upscaling << ',' << r.mu_x << ',' << r.mu_z << ','
              << r.mu_res << ',' << r.alpha_res << ',' << r.friction_factor
              << ',' << r.mu_x_reaction << ',' << r.max_depth_per_cycle << ','
              << r.max_wear_depth << ',' << r.volume_per_cycle << ','
              << r.increments << ',' << r.newton_iterations << ',' << r.cutbacks
              << ',' << r.rezones << '\n';
      }

    } // namespace


    template <int dim>
    void
    WearRunover<dim>::write_restart(
      const unsigned int                 passover,
      const double                       cycles,
      const std::vector<PassoverResult> &results) const
    {
      if (!is_root())
        return;
      const std::string file = parameters.output_directory + "/restart.bin";
      {
        std::ofstream out(file + ".new", std::ios::binary);
        base::write_binary(out, restart_magic);
        base::write_binary(out, static_cast<std::uint32_t>(dim));
        base::write_binary(out, passover);
        base::write_binary(out, cycles);
        base::write_binary(out, tool_surface->wear_depth());
        base::write_binary(out, results);
      }
      std::rename((file + ".new").c_str(), file.c_str());
    }


    template <int dim>
    bool
    WearRunover<dim>::read_restart(unsigned int                &passover,
                                   double                      &cycles,
                                   std::vector<PassoverResult> &results)
    {
      const std::string file = parameters.output_directory + "/restart.bin";
      std::ifstream     in(file, std::ios::binary);
      if (!in)
        return false;
      std::uint64_t       magic    = 0;
      std::uint32_t       file_dim = 0;
      std::vector<double> depth;
      base::read_binary(in, magic);
      base::read_binary(in, file_dim);
      base::read_binary(in, passover);
      base::read_binary(in, cycles);
      base::read_binary(in, depth);
      base::read_binary(in, results);
      if (!in || magic != restart_magic || file_dim != dim ||
          depth.size() != tool_surface->n_grid_nodes())
        throw InputError("resume",
                         file + " is not a restart file of this scene");
      tool_surface->set_wear(depth);
      if (elastic_tool)
        elastic_tool->update_geometry();
      return true;
    }


    template <int dim>
    std::vector<PassoverResult>
    WearRunover<dim>::run()
    {
      const std::string &dir = parameters.output_directory;
      prepare_output_directory(dir);
      if (is_root())
        write_used_parameters(prm, dir);

      unsigned int                passover = 0;
      double                      cycles   = 0.0;
      std::vector<PassoverResult> results;
      if (parameters.resume && !read_restart(passover, cycles, results))
        throw InputError("restart/resume",
                         "is true, but there is no " + dir + "/restart.bin");
      if (!parameters.resume)
        write_tool(0);
      if (const auto &measured = parameters.tool.measured)
        {
          if (is_root())
            write_topography(*measured, dir + "/measured_surface.csv");
          if (!measured->measured_weight.empty())
            std::cout << "measured surface made periodic by detrend and "
                         "blend: removed a plane of slopes "
                      << measured->removed_plane[1] << " along x and "
                      << measured->removed_plane[2]
                      << " along z (measured_surface.csv)" << std::endl;
        }

      std::cout << "wear_runover " << dim << "d: cut-out " << period_x;
      if (dim == 3)
        std::cout << " x " << period_z;
      std::cout << " mm, " << triangulation->n_active_cells() << " cells, "
                << dof_handler.n_dofs() << " unknowns, "
                << dealii::Utilities::MPI::sum(n_contact_points, communicator)
                << " contact points, F_ext = " << applied_force
                << (dim == 2 ? " N/mm" : " N");
      if (distributed())
        std::cout << ", " << n_processes << " MPI processes";
      std::cout << std::endl;

      std::string                  stop_reason = "target cycles reached";
      dealii::Timer                wall;
      unsigned int                 done = 0;
      const base::InterruptHandler interrupt_handler;
      auto summarise = [&](const bool completed, const std::string &reason) {
        // The peak resident memory of all processes (getrusage: kB).
        rusage usage;
        getrusage(RUSAGE_SELF, &usage);
        const double memory =
          dealii::Utilities::MPI::sum(usage.ru_maxrss / 1024.0, communicator);
        if (!is_root())
          return;
        std::ofstream out(dir + "/summary.json");
        const auto    times = computing_timer.get_summary_data(
          dealii::TimerOutput::total_wall_time);
        auto time_of = [&](const std::string &section) {
          const auto it = times.find(section);
          return it == times.end() ? 0.0 : it->second;
        };
        out << std::setprecision(10) << "{\n"
            << "  \"dimension\": " << dim << ",\n"
            << "  \"completed\": " << (completed ? "true" : "false") << ",\n"
            << "  \"stop_reason\": \"" << reason << "\",\n"
            << "  \"cut_out_length\": " << period_x << ",\n"
            << "  \"cut_out_width\": " << (dim == 3 ? period_z : 1.0) << ",\n"
            << "  \"cells\": " << triangulation->n_active_cells() << ",\n"
            << "  \"unknowns\": " << dof_handler.n_dofs() << ",\n"
            << "  \"passovers\": " << results.size() << ",\n"
            << "  \"cycles\": " << cycles << ",\n";
        if (!results.empty())
          out << "  \"initial_mu_x\": " << results.front().mu_x << ",\n"
              << "  \"final_mu_x\": " << results.back().mu_x << ",\n"
              << "  \"final_mu_z\": " << results.back().mu_z << ",\n"
              << "  \"final_mu_res\": " << results.back().mu_res << ",\n"
              << "  \"final_alpha_res\": " << results.back().alpha_res << ",\n"
              << "  \"final_m\": " << results.back().friction_factor << ",\n"
              << "  \"max_wear_depth\": " << results.back().max_wear_depth
              << ",\n";
        out << "  \"worn_volume\": " << tool_surface->worn_volume() << ",\n"
            << "  \"passovers_this_run\": " << done << ",\n"
            << "  \"mpi_processes\": " << n_processes << ",\n"
            << "  \"peak_memory_MB\": " << memory << ",\n"
            << "  \"wall_time\": " << wall.wall_time() << ",\n"
            << "  \"wall_time_assembly\": " << time_of("assembly") << ",\n"
            << "  \"wall_time_solve\": " << time_of("solve") << "\n}\n";
      };

      while (cycles < parameters.target_cycles - 0.5 &&
             results.size() < parameters.max_passovers)
        {
          if (parameters.stop_after_passovers > 0 &&
              done == parameters.stop_after_passovers)
            {
              stop_reason = "stop after passovers";
              std::cout << "Stopping after " << done
                        << " passovers as asked; resume with restart/resume = "
                           "true"
                        << std::endl;
              summarise(false, stop_reason);
              return results;
            }
          ++passover;
          std::vector<double> nodal_volume;
          PassoverResult      result;
          const double        start = wall.wall_time();
          try
            {
              // The root writes; elsewhere the stream stays closed.
              std::ofstream csv;
              if (is_root())
                csv.open(dir + "/passover-" +
                         dealii::Utilities::int_to_string(passover, 4) +
                         ".csv");
              result = run_passover(passover, cycles, nodal_volume, csv);
            }
          catch (const PassoverInterrupted &interrupted)
            {
              const std::string name = base::signal_name(interrupted.signal);
              summarise(false, name);
              throw base::Interrupted(
                interrupted.signal,
                "stopped by " + name + " in passover " +
                  std::to_string(passover) + "; restart.bin (after passover " +
                  std::to_string(passover - 1) + ") and summary.json are in " +
                  dir + ", resume with --set \"restart/resume=true\"");
            }
          catch (const std::runtime_error &error)
            {
              summarise(false, error.what());
              throw std::runtime_error(
                std::string(error.what()) + "; the " +
                std::to_string(results.size()) +
                " completed passovers and restart.bin are kept in " + dir);
            }

          // (3.34): the upscaling factor M keeps M max V_W <= delta_max l_e.
          std::vector<double> depth(nodal_volume.size());
          for (unsigned int i = 0; i < depth.size(); ++i)
            depth[i] = nodal_volume[i] / tool_surface->grid_node_area(i);
          if (parameters.periodic_tool_wear)
            depth = tool_surface->repeat_middle_period(depth);
          const double max_depth =
            *std::max_element(depth.begin(), depth.end());
          const double remaining =
            std::round(parameters.target_cycles - cycles);
          double M = remaining;
          if (max_depth > 0.0)
            M = std::floor(parameters.maximum_depth_ratio *
                           parameters.element_size / max_depth);
          if (parameters.max_cycles_per_passover > 0.0)
            M = std::min(M, std::floor(parameters.max_cycles_per_passover));
          M = std::max(1.0, std::min(M, remaining));
          for (double &d : depth)
            d *= M;
          tool_surface->add_wear(depth);
          if (elastic_tool)
            {
              tool_surface->set_deflection({});
              elastic_tool->update_geometry();
            }
          cycles += M;
          result.upscaling           = M;
          result.max_depth_per_cycle = max_depth;
          result.max_wear_depth =
            *std::max_element(tool_surface->wear_depth().begin(),
                              tool_surface->wear_depth().end());
          results.push_back(result);
          ++done;
          if (is_root())
            write_wear_history(dir + "/wear_history.csv", results);
          write_tool(passover);
          write_restart(passover, cycles, results);

          const double per_passover = (wall.wall_time() - start);
          const double left =
            std::ceil((parameters.target_cycles - cycles) / M) * per_passover;
          std::cout << "passover " << passover << ": cycles " << std::fixed
                    << std::setprecision(0) << std::setw(8) << cycles
                    << " (M = " << M << "), mu_x = " << std::setprecision(4)
                    << result.mu_x;
          if (dim == 3)
            std::cout << ", mu_z = " << result.mu_z;
          std::cout << std::defaultfloat << std::setprecision(4)
                    << ", max wear depth = " << result.max_wear_depth << " mm, "
                    << result.increments << " increments, "
                    << result.newton_iterations << " Newton, "
                    << result.cutbacks << " cut-backs";
          if (parameters.rezoning_strain > 0.0)
            std::cout << ", " << result.rezones << " rezones";
          if (parameters.print_timing)
            std::cout << ", ETA " << std::setprecision(3) << left << " s";
          std::cout << std::endl;
        }
      if (cycles < parameters.target_cycles - 0.5)
        stop_reason = "max passovers reached";
      summarise(cycles >= parameters.target_cycles - 0.5, stop_reason);
      if (parameters.print_timing)
        {
          computing_timer.print_summary();
          std::cout << "linear solves: " << tangent_solver->n_setups
                    << (linear_solver ==
                            solid::TangentSolver::Method::gmres_with_amg
                          ? " AMG hierarchies built, "
                          : " factorisations, ")
                    << tangent_solver->n_gmres_iterations << " GMRES iterations"
                    << std::endl;
        }
      return results;
    }


    template class WearRunover<2>;
    template class WearRunover<3>;
  } // namespace wear
} // namespace surfin
