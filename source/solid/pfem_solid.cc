#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/numerics/data_out.h>

#include <surfin/base/application.h>
#include <surfin/base/input_error.h>
#include <surfin/remeshing/boundary_refinement.h>
#include <surfin/remeshing/contact_mesh.h>
#include <surfin/remeshing/periodic_sides.h>
#include <surfin/solid/inexact_newton.h>
#include <surfin/solid/pfem_solid.h>
#include <surfin/solid/point_sparsity.h>
#include <surfin/solid/tangent_solver.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

namespace surfin
{
  namespace solid
  {
    namespace
    {
      /// Where pack_history() puts eps_p among the scalars.
      constexpr unsigned int plastic_strain = 0;

      /**
       * The quadrature history as transfer states at @p positions: tensor 0
       * F_n (a deformation, transferred with the chosen treatment), and for
       * a plastic material tensor 1 F_p (det = 1, always ISO2) and scalar
       * plastic_strain eps_p (linear).
       */
      void
      pack_history(const std::vector<QuadratureHistory> &history,
                   const bool                            plastic,
                   std::vector<dealii::Point<2>>       &&positions,
                   transfer::QuadratureStates           &states)
      {
        states.tensor_kinds = {transfer::TensorKind::deformation};
        states.scalar_kinds = {};
        if (plastic)
          {
            states.tensor_kinds.push_back(
              transfer::TensorKind::isochoric_deformation);
            states.scalar_kinds.push_back(transfer::ScalarKind::plain);
          }
        states.positions = std::move(positions);
        states.allocate();
        const unsigned int n_tensors = states.n_tensors();
        for (std::size_t q = 0; q < history.size(); ++q)
          {
            states.tensors[q * n_tensors] = history[q].F_history;
            if (plastic)
              {
                states.tensors[q * n_tensors + 1] = history[q].plastic.F_p;
                states.scalars[q * states.n_scalars() + plastic_strain] =
                  history[q].plastic.eps_p;
              }
          }
      }

      /// The inverse of pack_history().
      void
      unpack_history(const transfer::QuadratureStates &states,
                     std::vector<QuadratureHistory>   &history)
      {
        const unsigned int n_tensors = states.n_tensors();
        const bool         plastic   = n_tensors > 1;
        history.resize(states.n_points());
        for (std::size_t q = 0; q < history.size(); ++q)
          {
            history[q].F_history = states.tensors[q * n_tensors];
            if (plastic)
              {
                history[q].plastic.F_p = states.tensors[q * n_tensors + 1];
                history[q].plastic.eps_p =
                  states.scalars[q * states.n_scalars() + plastic_strain];
              }
          }
      }

      /// The periodic images of the scenes' left and right side edges,
      /// equal heights within 1e-9 of the cloud's extent (the tied
      /// displacements keep them equal up to rounding); throws
      /// PeriodicPairingError.
      std::vector<std::array<unsigned int, 2>>
      side_edge_pairs(const remeshing::PointCloud &cloud)
      {
        double extent = 0.0;
        for (const auto &x : cloud.X)
          extent = std::max({extent, std::abs(x[0]), std::abs(x[1])});
        return remeshing::periodic_pairs(cloud,
                                         Scene::left,
                                         Scene::right,
                                         1e-9 * extent);
      }
    } // namespace


    using dealii::types::global_dof_index;
    constexpr global_dof_index invalid_dof = dealii::numbers::invalid_dof_index;

    void
    PFEMSolid::declare_parameters(dealii::ParameterHandler &prm)
    {
      PFEMSolidParameters::declare_parameters(prm);
      declare_scene_parameters(prm);
    }


    PFEMSolid::PFEMSolid(dealii::ParameterHandler &prm)
        : prm(prm)
        , mapping(dealii::FE_SimplexP<2>(1))
        , computing_timer(std::cout,
                          dealii::TimerOutput::never,
                          dealii::TimerOutput::wall_times)
    {
      parameters.parse_parameters(prm);
      scene = create_scene(prm);
      prepare_output_directory(parameters.output_directory);

      double E_min = std::numeric_limits<double>::max();
      for (unsigned int b = 0; b < 2; ++b)
        {
          const auto     &material = parameters.material_of(b);
          ElementSettings settings;
          settings.type     = parameters.element;
          settings.material = materials::SolidMaterial(material);
          settings.stabilisation_over_shear =
            parameters.element == ElementType::p1p1
              ? parameters.stabilisation_factor_of(b) /
                  material.moduli().shear_modulus
              : 0.0;
          settings.density    = parameters.density;
          settings.inertia    = parameters.inertia;
          settings.body_force = parameters.body_force;
          kernels[b]          = std::make_unique<ElementKernel>(settings);
          const double K      = material.moduli().bulk_modulus;
          const double G      = material.moduli().shear_modulus;
          E_min               = std::min(E_min, 9.0 * K * G / (3.0 * K + G));
        }
      // E_min of (4.41).
      if (parameters.contact.enable)
        contact = std::make_unique<ContactFamily>(parameters.contact, E_min);

      using namespace dealii;
      switch (parameters.element)
        {
          case ElementType::tri3:
            fe = std::make_unique<FESystem<2>>(FE_SimplexP<2>(1), 2);
            break;
          case ElementType::tri6:
            fe = std::make_unique<FESystem<2>>(FE_SimplexP<2>(2), 2);
            break;
          case ElementType::p1p1:
            fe = std::make_unique<FESystem<2>>(FE_SimplexP<2>(1),
                                               2,
                                               FE_SimplexP<2>(1),
                                               1);
            break;
        }
      quadrature = three_point_triangle_rule();

      // The initial mesh of the scene (a fresh run makes it again), for the
      // errors it can show before any work.
      if (!parameters.resume)
        {
          remeshing::PointCloud cloud;
          scene->create_points(cloud);
          initial_mesh(cloud);
          if (scene->periodic_sides())
            try
              {
                side_edge_pairs(cloud);
              }
            catch (const remeshing::PeriodicPairingError &error)
              {
                throw InputError("scene",
                                 std::string("has periodic side "
                                             "edges, but ") +
                                   error.what());
              }
        }
      if (parameters.resume)
        require_parameter(std::filesystem::exists(parameters.output_directory +
                                                  "/restart.bin"),
                          "restart/resume",
                          "is true, but there is no restart file " +
                            parameters.output_directory + "/restart.bin");
    }


    PFEMSolid::~PFEMSolid() = default;


    const remeshing::PointCloud &
    PFEMSolid::point_cloud() const
    {
      return state->cloud;
    }


    remeshing::Mesh
    PFEMSolid::initial_mesh(remeshing::PointCloud &cloud) const
    {
      // The Delaunay mesh of the seed points gives d_avg of (2.54) for the
      // first alpha shape.
      remeshing::AlphaShapeParameters keep_all;
      keep_all.alpha       = 1e30;
      keep_all.length_mode = remeshing::CharacteristicLength::constant;
      keep_all.l_char      = 1.0;
      const remeshing::Mesh delaunay =
        remeshing::generate_body_meshes(cloud.X, cloud.group, {}, keep_all, {});
      cloud.d_avg = remeshing::average_neighbour_distance(cloud.X, delaunay);
      remeshing::Mesh mesh =
        remeshing::generate_body_meshes(cloud.X,
                                        cloud.group,
                                        delaunay.boundary_edges,
                                        parameters.alpha_shape,
                                        cloud.d_avg);
      if (mesh.cells.empty())
        throw InputError("remeshing/alpha",
                         "rejects every triangle of the initial point cloud");
      const unsigned int overlapping =
        remeshing::first_point_inside_other_body(cloud.X, mesh, cloud.group);
      if (overlapping != dealii::numbers::invalid_unsigned_int)
        {
          std::ostringstream problem;
          problem << "has bodies that overlap at the start: the point ("
                  << cloud.X[overlapping][0] << ", " << cloud.X[overlapping][1]
                  << ") of body " << cloud.group[overlapping]
                  << " lies inside another body";
          throw InputError("scene", problem.str());
        }
      return mesh;
    }


    const ElementKernel &
    PFEMSolid::kernel_of(const unsigned int cell) const
    {
      return *kernels[std::min(state->cloud.group[state->mesh.cells[cell][0]],
                               1u)];
    }


    bool
    PFEMSolid::plastic() const
    {
      return kernels[0]->settings().material.has_history() ||
             kernels[1]->settings().material.has_history();
    }


    void
    PFEMSolid::create_initial_state()
    {
      state = std::make_unique<State>();
      scene->create_points(state->cloud);
      state->mesh       = initial_mesh(state->cloud);
      const auto &cloud = state->cloud;

      state->history.assign(state->mesh.cells.size() * quadrature.size(),
                            QuadratureHistory());
      state->dt               = parameters.initial_time_step;
      state->next_output_time = parameters.output_interval;

      setup_system();
      state->solution.reinit(n_dofs);
      // Points the alpha shape left in no cell have no unknowns.
      if (parameters.element == ElementType::p1p1)
        for (unsigned int p = 0; p < cloud.size(); ++p)
          if (point_dofs[p][2] != invalid_dof)
            state->solution[point_dofs[p][2]] = cloud.phi[p];
      state->old_solution = state->solution;
      state->velocity.reinit(n_dofs);
    }


    bool
    PFEMSolid::vertex_dofs_only() const
    {
      return fe->n_dofs_per_line() == 0;
    }


    void
    PFEMSolid::build_dof_handler()
    {
      using namespace dealii;
      if (dof_handler_current)
        return;
      const auto &cloud = state->cloud;
      dof_handler.clear();
      triangulation.clear();
      remeshing::build_triangulation(cloud.X,
                                     state->mesh,
                                     cloud.boundary_tags,
                                     triangulation);
      dof_handler.reinit(triangulation);
      dof_handler.distribute_dofs(*fe);
      if (vertex_dofs_only())
        {
          std::vector<global_dof_index> new_number(n_dofs);
          for (const auto &cell : dof_handler.active_cell_iterators())
            for (unsigned int v = 0; v < 3; ++v)
              for (unsigned int c = 0; c < fe->n_components(); ++c)
                new_number[cell->vertex_dof_index(v, c)] =
                  point_dofs[cell->vertex_index(v)][c];
          dof_handler.renumber_dofs(new_number);
        }
      dof_handler_current = true;
    }


    void
    PFEMSolid::setup_system(const bool contact_mesh_current)
    {
      using namespace dealii;
      const auto        &cloud               = state->cloud;
      const auto        &cells               = state->mesh.cells;
      const unsigned int n_components        = fe->n_components();
      const unsigned int dofs_per_cell       = fe->n_dofs_per_cell();
      const auto         previous_point_dofs = std::move(point_dofs);
      point_dofs.assign(cloud.size(),
                        {{invalid_dof, invalid_dof, invalid_dof}});
      cell_dof_indices.resize(cells.size() * dofs_per_cell);
      dof_handler_current = false;
      if (vertex_dofs_only())
        {
          // Number the unknowns by point (point, then component), so that a
          // new mesh of the same points keeps the numbering and the LU
          // factors of an earlier tangent still precondition the new one.
          // Points in no cell have no unknowns. No deal.II mesh is needed for
          // that; build_dof_handler() makes one for the output.
          std::vector<bool> in_mesh(cloud.size(), false);
          for (const auto &cell : cells)
            for (const unsigned int p : cell)
              in_mesh[p] = true;
          n_dofs = 0;
          for (unsigned int p = 0; p < cloud.size(); ++p)
            if (in_mesh[p])
              for (unsigned int c = 0; c < n_components; ++c)
                point_dofs[p][c] = n_dofs++;
          // Local dof i of a linear element is component c of vertex v.
          for (std::size_t k = 0; k < cells.size(); ++k)
            for (unsigned int i = 0; i < dofs_per_cell; ++i)
              {
                const auto [c, v] = fe->system_to_component_index(i);
                cell_dof_indices[k * dofs_per_cell + i] =
                  point_dofs[cells[k][v]][c];
              }
        }
      else
        {
          build_dof_handler();
          n_dofs = dof_handler.n_dofs();
          std::vector<global_dof_index> dofs(dofs_per_cell);
          for (const auto &cell : dof_handler.active_cell_iterators())
            {
              for (unsigned int v = 0; v < 3; ++v)
                {
                  // The cell geometry reads the corners from the mesh.
                  AssertThrow(cell->vertex_index(v) ==
                                cells[cell->active_cell_index()][v],
                              ExcInternalError());
                  for (unsigned int c = 0; c < n_components; ++c)
                    point_dofs[cell->vertex_index(v)][c] =
                      cell->vertex_dof_index(v, c);
                }
              cell->get_dof_indices(dofs);
              std::copy(dofs.begin(),
                        dofs.end(),
                        cell_dof_indices.begin() +
                          cell->active_cell_index() * dofs_per_cell);
            }
        }
      if (!vertex_dofs_only() || point_dofs != previous_point_dofs)
        tangent_lu_valid = false;

      periodic_pairs.clear();
      if (scene->periodic_sides())
        try
          {
            periodic_pairs = side_edge_pairs(cloud);
          }
        catch (const remeshing::PeriodicPairingError &error)
          {
            // The remesh lost a point of a side edge (the alpha shape left
            // it out): a smaller step may keep it.
            throw StepFailure(std::string("periodic sides lost: ") +
                              error.what());
          }

      monitor_point = numbers::invalid_unsigned_int;
      reaction_points.clear();
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (point_dofs[p][0] == invalid_dof)
            continue;
          if (cloud.boundary_tags[p] & scene->monitor_tag())
            monitor_point = p;
          if (cloud.boundary_tags[p] & scene->reaction_tag())
            reaction_points.push_back(p);
        }

      // The reused LU factors belong to another sparsity pattern when the
      // contact couplings changed.
      if (contact && !contact_mesh_current && rebuild_contact_mesh())
        tangent_lu_valid = false;

      // TRI6: mid-edge dofs of boundary edges whose end points both carry a
      // prescribed condition are tied to the edge midpoint, (4.1). So are
      // those of edges between two nodes of the contact mesh: the contact
      // elements act on the corners only (as the thesis' TRI6), and a
      // mid-edge node free between them would sink into the other body
      // (the contact patch test then carries 4 % less, and not uniformly).
      midpoint_constraints.clear();
      if (parameters.element == ElementType::tri6)
        {
          std::vector<bool> in_contact_mesh(cloud.size(), false);
          if (contact)
            for (const auto &cell : contact->contact_mesh().cells)
              for (const unsigned int p : cell.nodes)
                in_contact_mesh[p] = true;
          std::vector<global_dof_index> face_dofs(fe->n_dofs_per_face());
          const unsigned int vertex_face_dofs = 2 * fe->n_dofs_per_vertex();
          for (const auto &cell : dof_handler.active_cell_iterators())
            for (const unsigned int f : cell->face_indices())
              {
                const auto face = cell->face(f);
                if (!face->at_boundary())
                  continue;
                const unsigned int a = face->vertex_index(0),
                                   b = face->vertex_index(1);
                // Periodic side edges are straight: their images must be.
                auto prescribed = [&](const unsigned int p) {
                  return scene->condition(cloud.boundary_tags[p]).any() ||
                         cloud.reference_nodal_force[p].norm_square() > 0 ||
                         (scene->periodic_sides() &&
                          (cloud.boundary_tags[p] &
                           (Scene::left | Scene::right)));
                };
                if (!(prescribed(a) && prescribed(b)) &&
                    !(in_contact_mesh[a] && in_contact_mesh[b]))
                  continue;
                face->get_dof_indices(face_dofs);
                for (unsigned int i = vertex_face_dofs; i < face_dofs.size();
                     ++i)
                  {
                    const unsigned int c =
                      fe->face_system_to_component_index(i).first;
                    midpoint_constraints.push_back(
                      {{face_dofs[i], point_dofs[a][c], point_dofs[b][c]}});
                  }
              }
        }

      dof_is_displacement.assign(n_dofs, true);
      for (std::size_t k = 0; k < cell_dof_indices.size(); ++k)
        dof_is_displacement[cell_dof_indices[k]] =
          fe->system_to_component_index(k % dofs_per_cell).first < 2;

      make_constraints(state->time);
      // Contact elements couple the points of their triangle and of their
      // base cell (TRI6: the corners only, as the thesis).
      if (vertex_dofs_only())
        {
          std::vector<std::array<unsigned int, 3>> coupled = cells;
          if (contact)
            for (const auto &triangle : contact->coupling_triangles())
              coupled.push_back(triangle);
          make_point_sparsity_pattern(coupled,
                                      point_dofs,
                                      n_components,
                                      n_dofs,
                                      constraints,
                                      sparsity_pattern);
        }
      else
        {
          DynamicSparsityPattern dsp(n_dofs);
          DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
          if (contact)
            {
              std::vector<global_dof_index> dofs;
              for (const auto &triangle : contact->coupling_triangles())
                {
                  dofs.clear();
                  for (const unsigned int p : triangle)
                    for (unsigned int c = 0; c < n_components; ++c)
                      dofs.push_back(point_dofs[p][c]);
                  constraints.add_entries_local_to_global(dofs, dsp, false);
                }
            }
          sparsity_pattern.copy_from(dsp);
        }
      system_matrix.reinit(sparsity_pattern);
      system_rhs.reinit(n_dofs);
      cell_geometry_valid = false;

      std::vector<bool> unconstrained(cells.size());
      for (unsigned int k = 0; k < cells.size(); ++k)
        unconstrained[k] = !has_constrained_dof(k);
      cell_matrix_entries = cell_entry_positions(sparsity_pattern,
                                                 cell_dof_indices,
                                                 dofs_per_cell,
                                                 unconstrained);
    }


    bool
    PFEMSolid::rebuild_contact_mesh()
    {
      dealii::TimerOutput::Scope timer(computing_timer, "contact mesh");
      return contact->rebuild(state->cloud.X, state->mesh, state->cloud.group);
    }


    bool
    PFEMSolid::has_constrained_dof(const unsigned int cell) const
    {
      const unsigned int n = fe->n_dofs_per_cell();
      const auto dofs      = cell_dof_indices.begin() + std::size_t(cell) * n;
      return std::any_of(dofs, dofs + n, [&](const auto dof) {
        return constraints.is_constrained(dof);
      });
    }


    void
    PFEMSolid::move_vertices()
    {
      cell_geometry_valid = false;
      if (!dof_handler_current)
        return;
      const auto &X = state->cloud.X;
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const unsigned int v : cell->vertex_indices())
          {
            const auto &x   = X[cell->vertex_index(v)];
            cell->vertex(v) = dealii::Point<2>(x[0], x[1]);
          }
    }


    double
    PFEMSolid::load_factor(const double time) const
    {
      return std::min(time / parameters.end_time, 1.0);
    }


    double
    PFEMSolid::make_constraints(const double time)
    {
      const auto &cloud = state->cloud;
      double      gap   = 0.0;
      constraints.clear();
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (point_dofs[p][0] == invalid_dof)
            continue;
          const PointCondition condition =
            scene->condition(cloud.boundary_tags[p]);
          for (unsigned int c = 0; c < 2; ++c)
            if (condition.fixed[c])
              {
                const global_dof_index dof = point_dofs[p][c];
                // While a new mesh is set up the solution vector may not
                // belong to it yet; only the structure counts then.
                const double current =
                  state->solution.size() == n_dofs ? state->solution[dof] : 0.0;
                const auto  &ramp = condition.ramp[c];
                const double factor =
                  ramp[1] > ramp[0]
                    ? std::clamp((load_factor(time) - ramp[0]) /
                                   (ramp[1] - ramp[0]),
                                 0.0,
                                 1.0)
                    : (load_factor(time) >= ramp[1] ? 1.0 : 0.0);
                const double missing =
                  condition.final_value[c] * factor - cloud.u[p][c] - current;
                constraints.add_line(dof);
                constraints.set_inhomogeneity(dof, missing);
                gap = std::max(gap, std::abs(missing));
              }
        }
      // Periodic sides: the unknowns of a right point follow its image on
      // the left, unless prescribed.
      for (const auto &[left, right] : periodic_pairs)
        for (unsigned int c = 0; c < fe->n_components(); ++c)
          if (!constraints.is_constrained(point_dofs[right][c]))
            {
              constraints.add_line(point_dofs[right][c]);
              constraints.add_entry(point_dofs[right][c],
                                    point_dofs[left][c],
                                    1.0);
            }
      for (const auto &[mid, a, b] : midpoint_constraints)
        if (!constraints.is_constrained(mid))
          {
            constraints.add_line(mid);
            constraints.add_entry(mid, a, 0.5);
            constraints.add_entry(mid, b, 0.5);
          }
      constraints.close();
      return gap;
    }


    CellGeometry
    PFEMSolid::cell_geometry_of(const unsigned int active_cell_index)
    {
      // Evaluated at the first use on a new mesh configuration, which is the
      // step's first assembly (or the output of the initial state).
      if (!cell_geometry_valid)
        {
          cell_geometry.reinit(*fe,
                               quadrature,
                               state->cloud.X,
                               state->mesh.cells);
          cell_geometry_valid = true;
        }
      return cell_geometry.cell(active_cell_index);
    }


    void
    PFEMSolid::for_each_cell(
      const std::function<void(const CellGeometry &, const LocalValues &)>
        &action)
    {
      const unsigned int n = fe->n_dofs_per_cell();
      LocalValues        local;
      local.dofs.resize(n);
      local.d.reinit(n);
      local.d_old.reinit(n);
      local.velocity.reinit(n);
      for (unsigned int k = 0; k < state->mesh.cells.size(); ++k)
        {
          std::copy_n(cell_dof_indices.begin() + std::size_t(k) * n,
                      n,
                      local.dofs.begin());
          for (unsigned int i = 0; i < n; ++i)
            {
              local.d[i]        = state->solution[local.dofs[i]];
              local.d_old[i]    = state->old_solution[local.dofs[i]];
              local.velocity[i] = state->velocity[local.dofs[i]];
            }
          local.cell_index = k;
          local.history =
            state->history.cbegin() + local.cell_index * quadrature.size();
          action(cell_geometry_of(local.cell_index), local);
        }
    }


    std::array<double, 2>
    PFEMSolid::assemble(const double time,
                        const double dt,
                        const bool   with_matrix)
    {
      using namespace dealii;
      TimerOutput::Scope timer(computing_timer, "assembly");
      if (with_matrix)
        system_matrix = 0;
      system_rhs = 0;
      internal_forces.reinit(n_dofs);

      const unsigned int n = fe->n_dofs_per_cell();
      FullMatrix<double> cell_matrix(n, n);
      Vector<double>     cell_residual(n);
      // deal.II keeps the matrix entries in one array, in the order of the
      // sparsity pattern's global entry indices (row by row, the diagonal
      // first in each row of a square matrix).
      double *const matrix_values = &system_matrix.diag_element(0);
      Assert(&system_matrix.diag_element(n_dofs - 1) ==
               matrix_values + sparsity_pattern(n_dofs - 1, n_dofs - 1),
             ExcInternalError());

      for_each_cell([&](const CellGeometry &geometry,
                        const LocalValues  &local) {
        const auto &dofs = local.dofs;
        kernel_of(local.cell_index)
          .assemble(geometry,
                    local.history,
                    local.d,
                    local.d_old,
                    local.velocity,
                    dt,
                    cell_residual,
                    with_matrix ? &cell_matrix : nullptr);
        for (unsigned int i = 0; i < n; ++i)
          internal_forces[dofs[i]] += cell_residual[i];
        cell_residual *= -1.0;
        // Cells without constrained dofs (those with matrix positions) add
        // directly: what distribute_local_to_global() does for them, without
        // its sorting, bookkeeping and searches in the sparsity pattern.
        const unsigned int *entry =
          cell_matrix_entries.data() + std::size_t(local.cell_index) * n * n;
        Assert((*entry != numbers::invalid_unsigned_int) ==
                 !has_constrained_dof(local.cell_index),
               ExcInternalError());
        if (*entry != numbers::invalid_unsigned_int)
          {
            if (with_matrix)
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  matrix_values[*entry++] += cell_matrix(i, j);
            for (unsigned int i = 0; i < n; ++i)
              system_rhs[dofs[i]] += cell_residual[i];
          }
        else if (with_matrix)
          constraints.distribute_local_to_global(
            cell_matrix, cell_residual, dofs, system_matrix, system_rhs, true);
        else
          constraints.distribute_local_to_global(cell_residual,
                                                 dofs,
                                                 system_rhs);
      });

      if (contact)
        assemble_contact(with_matrix);

      // Dead-load nodal forces, defined on the reference configuration.
      const auto &cloud = state->cloud;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (point_dofs[p][0] != invalid_dof)
          for (unsigned int c = 0; c < 2; ++c)
            if (!constraints.is_constrained(point_dofs[p][c]))
              system_rhs[point_dofs[p][c]] +=
                load_factor(time) * cloud.reference_nodal_force[p][c];

      std::array<double, 2> norms = {{0.0, 0.0}};
      for (unsigned int i = 0; i < system_rhs.size(); ++i)
        norms[dof_is_displacement[i] ? 0 : 1] += system_rhs[i] * system_rhs[i];
      norms[0] = std::sqrt(norms[0]);
      norms[1] = std::sqrt(norms[1]);

      // The linear system with the phi equations weighted by phi_weight().
      if (parameters.element == ElementType::p1p1)
        for (unsigned int i = 0; i < system_rhs.size(); ++i)
          if (!dof_is_displacement[i])
            {
              system_rhs[i] *= phi_weight();
              if (with_matrix)
                for (auto entry = system_matrix.begin(i);
                     entry != system_matrix.end(i);
                     ++entry)
                  entry->value() *= phi_weight();
            }
      if (!std::isfinite(norms[0]) || !std::isfinite(norms[1]))
        throw StepFailure("the residual is not finite");
      return norms;
    }


    void
    PFEMSolid::assemble_contact(const bool with_matrix)
    {
      using namespace dealii;
      const unsigned int            n_components = fe->n_components();
      const auto                    values = point_values(state->solution);
      std::array<unsigned int, 4>   points;
      Vector<double>                residual;
      FullMatrix<double>            matrix;
      std::vector<global_dof_index> dofs(4 * n_components);
      contact_forces.reinit(n_dofs);
      for (unsigned int k = 0; k < contact->n_elements(); ++k)
        {
          const unsigned int base = contact->contact_mesh().cells[k].base_cell;
          contact->assemble(k,
                            kernel_of(base),
                            state->history[base * quadrature.size()],
                            values,
                            n_components,
                            points,
                            residual,
                            with_matrix ? &matrix : nullptr);
          for (unsigned int i = 0; i < 4; ++i)
            for (unsigned int c = 0; c < n_components; ++c)
              dofs[i * n_components + c] = point_dofs[points[i]][c];
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              internal_forces[dofs[i]] += residual[i];
              contact_forces[dofs[i]] += residual[i];
            }
          residual *= -1.0;
          if (with_matrix)
            constraints.distribute_local_to_global(
              matrix, residual, dofs, system_matrix, system_rhs, true);
          else
            constraints.distribute_local_to_global(residual, dofs, system_rhs);
        }
    }


    ContactFamily::PointValues
    PFEMSolid::point_values(const dealii::Vector<double> &unknowns) const
    {
      const bool mixed = parameters.element == ElementType::p1p1;
      return [this, &unknowns, mixed](const unsigned int    p,
                                      dealii::Tensor<1, 2> &du,
                                      double               &phi) {
        for (unsigned int c = 0; c < 2; ++c)
          du[c] = unknowns[point_dofs[p][c]];
        phi = mixed ? unknowns[point_dofs[p][2]] : 1.0;
      };
    }


    void
    PFEMSolid::predict_contact_statuses(const double dt)
    {
      const unsigned int n_q = quadrature.size();
      contact->predict_statuses(
        [this](const unsigned int cell) -> const ElementKernel & {
          return kernel_of(cell);
        },
        [this, n_q](const unsigned int cell) -> const QuadratureHistory & {
          return state->history[cell * n_q];
        },
        point_values(state->old_solution),
        [this](const unsigned int p) {
          dealii::Tensor<1, 2> v;
          for (unsigned int c = 0; c < 2; ++c)
            v[c] = state->velocity[point_dofs[p][c]];
          return v;
        },
        state->cloud.stress_rate,
        dt);
    }


    std::vector<dealii::SymmetricTensor<2, 2>>
    PFEMSolid::nodal_stress_rate(const double dt) const
    {
      // The stress of each cell as the contact elements take it from their
      // base cell, at the end and the start of the step.
      const auto                        &s     = *state;
      const auto                         end   = point_values(s.solution);
      const auto                         start = point_values(s.old_solution);
      const unsigned int                 n_q   = quadrature.size();
      std::array<std::vector<double>, 3> cell_rates;
      for (auto &rates : cell_rates)
        rates.resize(s.mesh.cells.size());
      for (unsigned int c = 0; c < s.mesh.cells.size(); ++c)
        {
          const auto stress_at = [&](const ContactFamily::PointValues &at) {
            return base_cell_stress(
              kernel_of(c), s.history[c * n_q], s.cloud.X, s.mesh.cells[c], at);
          };
          const auto rate  = (stress_at(end) - stress_at(start)) / dt;
          cell_rates[0][c] = rate[0][0];
          cell_rates[1][c] = rate[1][1];
          cell_rates[2][c] = rate[0][1];
        }
      std::array<std::vector<double>, 3> nodal;
      for (unsigned int i = 0; i < 3; ++i)
        nodal[i] = remeshing::volume_weighted_nodal_average(s.cloud.X,
                                                            s.mesh,
                                                            cell_rates[i]);
      std::vector<dealii::SymmetricTensor<2, 2>> rates(s.cloud.size());
      for (unsigned int p = 0; p < rates.size(); ++p)
        {
          rates[p][0][0] = nodal[0][p];
          rates[p][1][1] = nodal[1][p];
          rates[p][0][1] = nodal[2][p];
        }
      return rates;
    }


    void
    PFEMSolid::forget_solver_history()
    {
      tangent_lu_valid = false;
      quadratic_rate   = {{0.0, 0.0}};
    }


    std::vector<dealii::types::global_dof_index>
    PFEMSolid::factorisation_patch() const
    {
      const auto       &cells = state->mesh.cells;
      const auto       &marks = remeshed_since_factorisation;
      std::vector<bool> in_patch(state->cloud.size(), false);
      if (marks.size() == in_patch.size())
        for (const auto &cell : cells)
          if (marks[cell[0]] || marks[cell[1]] || marks[cell[2]])
            for (const unsigned int p : cell)
              in_patch[p] = true;
      std::vector<dealii::types::global_dof_index> patch;
      for (unsigned int p = 0; p < in_patch.size(); ++p)
        if (in_patch[p])
          for (const auto dof : point_dofs[p])
            if (dof != invalid_dof)
              patch.push_back(dof);
      return patch;
    }


    double
    PFEMSolid::phi_weight() const
    {
      return parameters.material.moduli().bulk_modulus;
    }


    unsigned int
    PFEMSolid::solve_step(const double time, const double dt)
    {
      std::array<double, 2> reference = {{0.0, 0.0}}, previous = reference,
                            before_previous = reference;
      dealii::Vector<double> delta(n_dofs);
      const auto             threshold = [&](const unsigned int block) {
        return std::max(parameters.relative_tolerance * reference[block],
                        parameters.absolute_tolerance);
      };
      // Solve with GMRES preconditioned by the LU factors of an earlier
      // tangent (it changes little from one iteration or step to the next)
      // and refactorise only where there are none or GMRES stalls. Where
      // the factors are refreshed depends only on the run's own history
      // since the last restart file (see run()), so a resumed run repeats
      // the uninterrupted one.
      // Start from the motion of the last step continued over dt.
      if (contact)
        {
          contact->start_step();
          predict_contact_statuses(dt);
        }
      if (parameters.velocity_predictor)
        for (unsigned int i = 0; i < delta.size(); ++i)
          if (dof_is_displacement[i])
            state->solution[i] =
              state->old_solution[i] + dt * state->velocity[i];
      // The iteration at which the contact statuses freeze (later after a
      // release of a contradicted set), and the releases so far.
      unsigned int freeze_at  = parameters.contact.freeze_active_set_after;
      unsigned int n_releases = 0;
      for (unsigned int iteration = 0;
           iteration <= parameters.max_newton_iterations;
           ++iteration)
        {
          // Quadratic convergence (r_k = C r_{k-1}^2, C from the last two
          // iterations) predicts whether this iterate converges; then the
          // tangent it would assemble is never used, so only the residual is
          // assembled (and the tangent after all if the prediction fails).
          bool predicted_converged = iteration >= 2;
          for (unsigned int b = 0; b < 2; ++b)
            if (before_previous[b] > 0)
              {
                const double predicted =
                  previous[b] * previous[b] * previous[b] /
                  (before_previous[b] * before_previous[b]);
                predicted_converged =
                  predicted_converged && predicted <= 0.1 * threshold(b);
              }
          // Where the last correction inverts an element (typical right
          // after a remesh changed the connectivity), step back half of it,
          // up to 6 times.
          if (contact && iteration == freeze_at)
            contact->freeze_active_set();
          // Once the contact statuses are frozen the step's problem is
          // smooth, but a large step can start outside Newton's region of
          // convergence, where full corrections make the residual wander
          // (hertz_cylinder.prm at dt = 0.125: 1e5..1e7 for 16 iterations
          // with a frozen set). There the correction is halved, up to 4
          // times, while the residual grows.
          const bool backtrack =
            contact && contact->active_set_frozen() && iteration > freeze_at;
          std::array<double, 2> norms;
          double                dirichlet_gap = 0;
          for (unsigned int cut = 0, halving = 0;;)
            {
              try
                {
                  dirichlet_gap = make_constraints(time);
                  norms         = assemble(time, dt, !predicted_converged);
                }
              catch (const StepFailure &)
                {
                  if (iteration == 0 || cut == 6)
                    throw;
                  ++cut;
                  delta *= 0.5;
                  state->solution -= delta;
                  continue;
                }
              bool grew = false;
              for (unsigned int b = 0; b < 2; ++b)
                grew =
                  grew || (norms[b] > previous[b] && norms[b] > threshold(b));
              if (!backtrack || !grew || halving == 4)
                break;
              ++halving;
              delta *= 0.5;
              state->solution -= delta;
              if (parameters.verbose_newton)
                std::cout << "    residual grew to " << std::scientific
                          << std::setprecision(3) << norms[0]
                          << ": correction halved" << std::endl;
            }
          // A changed active set is a new problem: not converged yet.
          const bool active_set_changed =
            contact && contact->active_set_changed();
          if (iteration == 0)
            reference = norms;
          if (iteration == 1)
            for (unsigned int b = 0; b < 2; ++b)
              quadratic_rate[b] = reference[b] > 0
                                    ? norms[b] / (reference[b] * reference[b])
                                    : 0.0;
          if (parameters.verbose_newton)
            {
              // The reduction against the first residual as a power of ten:
              // a number that a comparison of logs sees, where the norms
              // themselves fall below its absolute tolerance.
              std::ostringstream line;
              const auto         print = [&](const char        *name,
                                     const unsigned int block) {
                line << "  |r_" << name << "| = " << std::scientific
                     << std::setprecision(3) << norms[block];
                if (iteration > 0 && reference[block] > 0 && norms[block] > 0)
                  line << " (10^" << std::fixed << std::setprecision(2)
                       << std::log10(norms[block] / reference[block])
                       << " of the first)";
              };
              line << "    newton " << std::setw(2) << iteration;
              print("u", 0);
              if (parameters.element == ElementType::p1p1)
                print("phi", 1);
              if (contact)
                line << "  contact " << contact->n_active() << " active"
                     << (active_set_changed ? ", set changed" : "");
              std::cout << line.str() << std::endl;
            }
          if (iteration > 0 && dirichlet_gap <= 1e-12 && !active_set_changed)
            {
              bool converged = true, stagnated = true, small = true;
              for (unsigned int b = 0; b < 2; ++b)
                {
                  converged = converged && norms[b] <= threshold(b);
                  stagnated = stagnated && norms[b] >= 0.2 * previous[b];
                  small     = small && norms[b] <= 1e-6 * reference[b];
                }
              // Round-off floor: the residual no longer decreases, and it is
              // already small or the last correction was negligible against
              // the increment of the step (stiff laws put the floor high, e.g.
              // about 4e-11 N for K = 1e5 MPa).
              if (!converged && iteration > 1 && stagnated && !small)
                {
                  double correction = 0, increment = 0;
                  for (unsigned int i = 0; i < delta.size(); ++i)
                    if (dof_is_displacement[i])
                      {
                        correction = std::max(correction, std::abs(delta[i]));
                        increment  = std::max(increment,
                                             std::abs(state->solution[i] -
                                                      state->old_solution[i]));
                      }
                  small = correction <= 1e-8 * increment;
                }
              if (converged || (iteration > 1 && stagnated && small))
                {
                  // A frozen set that the converged state contradicts (an
                  // element at the contact edge left active in tension) is
                  // released and the iteration goes on from here.
                  const unsigned int n_contradicted =
                    contact && contact->active_set_frozen()
                      ? contact->n_contradicted_statuses()
                      : 0;
                  if (n_contradicted == 0)
                    return iteration;
                  if (n_releases == parameters.contact.active_set_releases)
                    {
                      if (parameters.contact.active_set_releases == 0)
                        return iteration;
                      throw StepFailure(
                        "the converged state contradicts the frozen contact "
                        "statuses of " +
                        std::to_string(n_contradicted) + " elements");
                    }
                  ++n_releases;
                  contact->release_active_set();
                  freeze_at =
                    iteration + 1 + parameters.contact.freeze_active_set_after;
                  if (parameters.verbose_newton)
                    std::cout << "    " << n_contradicted
                              << " contact statuses contradicted: the set is "
                                 "released"
                              << std::endl;
                }
            }
          if (norms[0] > 1e8 * std::max(reference[0], 1.0))
            throw StepFailure("the Newton iteration diverges");
          if (predicted_converged)
            assemble(time, dt, true);
          before_previous = previous;
          previous        = norms;
          if (iteration == parameters.max_newton_iterations)
            break;

          {
            dealii::TimerOutput::Scope timer(computing_timer, "solve");
            bool                       solved = false;
            // The factors corrected on the patch around the cells remeshed
            // since they were computed. The patch block is factorised in
            // every Newton iteration, so a large patch (a guard: more than a
            // quarter of the unknowns; on the 32x32 block at most 12 %) is
            // not corrected but factorised with the whole tangent.
            const auto patch =
              tangent_lu_valid ? factorisation_patch()
                               : std::vector<dealii::types::global_dof_index>();
            if (tangent_lu_valid && parameters.gmres_iterations > 0 &&
                patch.size() <= n_dofs / 4)
              {
                // An inexact Newton step, with the rate of quadratic
                // convergence of this step's last two iterations (in the
                // first iteration that of the last step's first two).
                std::array<NewtonBlock, 2> blocks;
                for (unsigned int b = 0; b < 2; ++b)
                  {
                    blocks[b].residual = norms[b];
                    blocks[b].rate =
                      iteration == 0 ? quadratic_rate[b]
                      : before_previous[b] > 0
                        ? norms[b] / (before_previous[b] * before_previous[b])
                        : 0.0;
                    blocks[b].threshold = threshold(b);
                    blocks[b].weight    = b == 0 ? 1.0 : phi_weight();
                  }
                const double tolerance =
                  inexact_newton_tolerance(parameters.gmres_tolerance,
                                           system_rhs.l2_norm(),
                                           blocks);
                try
                  {
                    const PatchCorrectedLU preconditioner(tangent_lu,
                                                          system_matrix,
                                                          patch);
                    const unsigned int     gmres_iterations =
                      solve_with_gmres(system_matrix,
                                       delta,
                                       system_rhs,
                                       preconditioner,
                                       parameters.gmres_iterations,
                                       tolerance);
                    solved = true;
                    if (parameters.verbose_newton)
                      {
                        std::cout
                          << "    GMRES with reused LU: " << gmres_iterations
                          << " iterations";
                        if (!patch.empty())
                          std::cout << " (corrected on " << patch.size()
                                    << " unknowns)";
                        std::cout << std::endl;
                      }
                  }
                catch (const dealii::SolverControl::NoConvergence &)
                  {
                    if (parameters.verbose_newton)
                      std::cout << "    GMRES with reused LU stalled, "
                                   "refactorising"
                                << std::endl;
                  }
                catch (const std::runtime_error &)
                  {
                    // A singular patch block: factorise the whole tangent.
                  }
              }
            if (!solved)
              {
                try
                  {
                    dealii::TimerOutput::Scope factorisation_timer(
                      computing_timer, "solve: LU factorisation");
                    tangent_lu.factorize(system_matrix);
                  }
                catch (const std::exception &)
                  {
                    tangent_lu_valid = false;
                    throw StepFailure("the tangent matrix is singular");
                  }
                tangent_lu.vmult(delta, system_rhs);
                tangent_lu_valid = true;
                remeshed_since_factorisation.assign(state->cloud.size(), false);
              }
          }
          constraints.distribute(delta);
          state->solution += delta;
          for (const double value : state->solution)
            if (!std::isfinite(value))
              throw StepFailure("the solution is not finite");
        }
      throw StepFailure("Newton did not converge in " +
                        std::to_string(parameters.max_newton_iterations) +
                        " iterations");
    }


    double
    PFEMSolid::reaction_force(const unsigned int component) const
    {
      // The internal (and inertia) forces at the loaded dofs, without the
      // constraints, of the last assembly (the converged Newton iterate):
      // what the support exerts on the body.
      dealii::Vector<double> residual = internal_forces;
      // TRI6: what a mid-edge node tied by (4.1) carries goes half to each
      // corner, as in the condensed system.
      for (const auto &[mid, a, b] : midpoint_constraints)
        {
          residual[a] += 0.5 * residual[mid];
          residual[b] += 0.5 * residual[mid];
        }
      double force = 0.0;
      for (const unsigned int p : reaction_points)
        force += residual[point_dofs[p][component]];
      return force;
    }


    double
    PFEMSolid::monitor_displacement() const
    {
      if (monitor_point == dealii::numbers::invalid_unsigned_int)
        return 0.0;
      return state->cloud.u[monitor_point][1] +
             state->solution[point_dofs[monitor_point][1]];
    }


    std::vector<dealii::Point<2>>
    PFEMSolid::quadrature_points(const dealii::Vector<double> *displacement)
    {
      using namespace dealii;
      // The cells are straight-sided triangles (TRI6 too: its mid-edge nodes
      // sit on the straight edges of the mesh), so a quadrature point is the
      // barycentric combination of the vertices with the weights of its
      // reference position; vertex 0, 1, 2 of the reference triangle are
      // (0, 0), (1, 0), (0, 1).
      const unsigned int                 n_q = quadrature.size();
      std::vector<std::array<double, 3>> barycentric(n_q);
      for (unsigned int q = 0; q < n_q; ++q)
        {
          const Point<2> &xi = quadrature.point(q);
          barycentric[q]     = {{1.0 - xi[0] - xi[1], xi[0], xi[1]}};
        }
      const unsigned int    n     = fe->n_dofs_per_cell();
      const auto           &cells = state->mesh.cells;
      const auto           &X     = state->cloud.X;
      std::vector<Point<2>> points(cells.size() * n_q);
      for (std::size_t k = 0; k < cells.size(); ++k)
        {
          std::optional<CellGeometry> geometry;
          if (displacement)
            geometry = cell_geometry_of(k);
          const global_dof_index *dofs = cell_dof_indices.data() + k * n;
          for (unsigned int q = 0; q < n_q; ++q)
            {
              Point<2> x;
              for (unsigned int v = 0; v < 3; ++v)
                x += barycentric[q][v] * X[cells[k][v]];
              if (displacement)
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const unsigned int c =
                      fe->system_to_component_index(i).first;
                    if (c < 2)
                      x[c] +=
                        (*displacement)[dofs[i]] * geometry->shape_value(i, q);
                  }
              points[k * n_q + q] = x;
            }
        }
      return points;
    }


    void
    PFEMSolid::nodal_to_dofs(const std::vector<remeshing::Vector2> &values,
                             dealii::Vector<double> &vector) const
    {
      for (unsigned int p = 0; p < values.size(); ++p)
        if (point_dofs[p][0] != invalid_dof)
          for (unsigned int c = 0; c < 2; ++c)
            vector[point_dofs[p][c]] = values[p][c];
      if (parameters.element != ElementType::tri6)
        return;
      // Mid-edge nodes sit on the straight edges: linear interpolation.
      std::vector<global_dof_index> face_dofs(fe->n_dofs_per_face());
      const unsigned int vertex_face_dofs = 2 * fe->n_dofs_per_vertex();
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          {
            const auto face = cell->face(f);
            face->get_dof_indices(face_dofs);
            for (unsigned int i = vertex_face_dofs; i < face_dofs.size(); ++i)
              {
                const unsigned int c =
                  fe->face_system_to_component_index(i).first;
                vector[face_dofs[i]] = 0.5 * (values[face->vertex_index(0)][c] +
                                              values[face->vertex_index(1)][c]);
              }
          }
    }


    void
    PFEMSolid::accept_step(const double dt)
    {
      auto                  &s = *state;
      dealii::Vector<double> velocity(n_dofs);
      for (unsigned int i = 0; i < velocity.size(); ++i)
        if (dof_is_displacement[i])
          velocity[i] = (s.solution[i] - s.old_solution[i]) / dt;

      // The history at the end of the step, at the old quadrature points.
      using namespace dealii;
      const bool                     plastic = this->plastic();
      std::vector<QuadratureHistory> updated;
      if (moves_mesh() || plastic)
        {
          updated.resize(s.history.size());
          for_each_cell(
            [&](const CellGeometry &geometry, const LocalValues &local) {
              kernel_of(local.cell_index)
                .updated_history(geometry,
                                 local.history,
                                 local.d,
                                 updated.begin() +
                                   local.cell_index * quadrature.size());
            });
        }

      // The traction history of the contact prediction, from the history
      // at the start of the step.
      if (contact && parameters.contact.predict_tractions)
        s.cloud.stress_rate = nodal_stress_rate(dt);

      if (!moves_mesh())
        {
          // Total Lagrangian: F_history stays I, only the plastic history
          // advances.
          for (std::size_t q = 0; q < updated.size(); ++q)
            s.history[q].plastic = updated[q].plastic;
          s.old_solution = s.solution;
          s.velocity     = velocity;
          return;
        }

      // Keep the updated history at the moved quadrature points for the
      // transfer.
      pack_history(updated,
                   plastic,
                   quadrature_points(&s.solution),
                   old_states);

      auto &cloud = s.cloud;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (point_dofs[p][0] != invalid_dof)
          {
            for (unsigned int c = 0; c < 2; ++c)
              {
                const double delta = s.solution[point_dofs[p][c]];
                cloud.X[p][c] += delta;
                cloud.u[p][c] += delta;
                cloud.velocity[p][c] = velocity[point_dofs[p][c]];
              }
            if (parameters.element == ElementType::p1p1)
              cloud.phi[p] = s.solution[point_dofs[p][2]];
          }
    }


    PFEMSolid::RemeshStatistics
    PFEMSolid::remesh()
    {
      auto            &s     = *state;
      auto            &cloud = s.cloud;
      RemeshStatistics statistics;
      // FEM, and PFEM steps without a connectivity change, keep the cells.
      bool same_cells = !parameters.remesh;
      // For each new cell the index of the previous cell with the same
      // points, if the remesh kept it.
      std::vector<unsigned int> kept_cell_origin;
      {
        dealii::TimerOutput::Scope timer(computing_timer, "remeshing");
        if (parameters.remesh)
          {
            // d_avg of (2.54) on the previous mesh, at the new placements.
            cloud.d_avg =
              remeshing::average_neighbour_distance(cloud.X, s.mesh);

            // Point insertion and removal (Algorithm 1) on the previous
            // mesh.
            std::vector<std::array<unsigned int, 2>> constrained_edges =
              s.mesh.boundary_edges;
            std::vector<unsigned int> new_index;
            // The smoothed plastic strain per point (4.3.1), for the
            // insertion criterion and the material separation.
            std::vector<double> strain =
              parameters.point_adaptivity.enable ||
                  parameters.material_separation.enable
                ? nodal_plastic_strain()
                : std::vector<double>();
            // Self-contact (4.3.5): the candidates of the last contact mesh
            // move inwards for the CDT and the alpha shape of the bulk.
            std::vector<remeshing::Vector2> cdt_offsets;
            if (contact && parameters.contact.mesh.self_contact)
              cdt_offsets = remeshing::self_contact_offsets(
                cloud.X, s.mesh, contact->contact_mesh(), cloud.group);
            if (parameters.point_adaptivity.enable)
              {
                auto result =
                  remeshing::adapt_points(cloud,
                                          s.mesh,
                                          strain,
                                          parameters.point_adaptivity,
                                          periodic_pairs);
                // The new points' strain from their parents.
                std::vector<double> adapted(cloud.size(), 0.0);
                for (unsigned int p = 0; p < cloud.size(); ++p)
                  for (unsigned int k = 0; k < result.parents[p].n_parents; ++k)
                    adapted[p] += result.parents[p].weight[k] *
                                  strain[result.parents[p].parent[k]];
                strain = std::move(adapted);
                // An inserted point between two candidates moves with them.
                if (!cdt_offsets.empty())
                  {
                    std::vector<remeshing::Vector2> offsets(cloud.size());
                    for (unsigned int p = 0; p < cloud.size(); ++p)
                      for (unsigned int k = 0; k < result.parents[p].n_parents;
                           ++k)
                        offsets[p] += result.parents[p].weight[k] *
                                      cdt_offsets[result.parents[p].parent[k]];
                    cdt_offsets = std::move(offsets);
                  }
                statistics.n_inserted = result.n_inserted();
                statistics.n_removed  = result.n_removed();
                constrained_edges     = std::move(result.boundary_edges);
                new_index             = std::move(result.new_index);
              }

            std::vector<remeshing::Point2> moved;
            if (!cdt_offsets.empty())
              {
                moved = cloud.X;
                for (unsigned int p = 0; p < moved.size(); ++p)
                  moved[p] += cdt_offsets[p];
              }
            const std::vector<remeshing::Point2> &cdt_placements =
              cdt_offsets.empty() ? cloud.X : moved;
            remeshing::Mesh mesh;
            try
              {
                // Material separation (4.3.3): alpha scaled down with the
                // triangle's mean smoothed plastic strain.
                std::function<double(const std::array<unsigned int, 3> &)>
                  alpha_scale;
                // A triangle that passes the plain test but not the reduced
                // one is material that separates (a crack).
                if (parameters.material_separation.enable)
                  alpha_scale = [&](const std::array<unsigned int, 3> &cell) {
                    const double factor =
                      parameters.material_separation.alpha_factor(
                        (strain[cell[0]] + strain[cell[1]] + strain[cell[2]]) /
                        3.0);
                    if (factor < 1.0 &&
                        remeshing::passes_alpha_test(cdt_placements,
                                                     cell,
                                                     parameters.alpha_shape,
                                                     cloud.d_avg,
                                                     1.0) &&
                        !remeshing::passes_alpha_test(cdt_placements,
                                                      cell,
                                                      parameters.alpha_shape,
                                                      cloud.d_avg,
                                                      factor))
                      ++statistics.n_separated_cells;
                    return factor;
                  };
                mesh = remeshing::generate_body_meshes(cdt_placements,
                                                       cloud.group,
                                                       constrained_edges,
                                                       parameters.alpha_shape,
                                                       cloud.d_avg,
                                                       parameters.mesh_region,
                                                       alpha_scale);
                if (parameters.boundary_refinement)
                  remeshing::remove_cells_outside_previous_boundary(
                    cdt_placements, constrained_edges, mesh);
                statistics.n_left_cells =
                  remeshing::remove_parts_outside(cloud.X,
                                                  parameters.cut_out_x_range,
                                                  parameters.cut_out_y_range,
                                                  mesh);
              }
            catch (const std::exception &error)
              {
                // E.g. the previous boundary now crosses itself.
                throw StepFailure(std::string("remeshing failed: ") +
                                  error.what());
              }
            if (mesh.cells.empty())
              throw StepFailure("the alpha shape rejects every triangle");

            kept_cell_origin =
              remeshing::previous_cell_indices(s.mesh, new_index, mesh);
            statistics.n_changed_cells =
              std::count(kept_cell_origin.begin(),
                         kept_cell_origin.end(),
                         dealii::numbers::invalid_unsigned_int);

            // Points the alpha shape left without a cell leave the body.
            const bool compacted = remeshing::remove_unused_points(cloud, mesh);
            same_cells           = !compacted && statistics.n_inserted == 0 &&
                         statistics.n_removed == 0 &&
                         mesh.cells == s.mesh.cells;
            s.mesh = std::move(mesh);
            remeshed_since_factorisation.resize(cloud.size(), false);
            for (unsigned int c = 0; c < s.mesh.cells.size(); ++c)
              if (kept_cell_origin[c] == dealii::numbers::invalid_unsigned_int)
                for (const unsigned int p : s.mesh.cells[c])
                  remeshed_since_factorisation[p] = true;
          }
        // The contact mesh follows the bodies in every step; new couplings
        // need a new sparsity pattern (and the reused LU factors are those
        // of another one).
        bool contact_mesh_current = false;
        if (same_cells && contact && rebuild_contact_mesh())
          {
            same_cells           = false;
            contact_mesh_current = true;
            tangent_lu_valid     = false;
          }
        if (same_cells)
          move_vertices();
        else
          setup_system(contact_mesh_current);
      }

      {
        dealii::TimerOutput::Scope timer(computing_timer, "transfer");
        // Same cells in the same order: the quadrature points keep their
        // index. With linear displacements (TRI3, P1P1) they also keep their
        // position, where the transfer would copy them anyway; TRI6 moves
        // them (its mid-edge nodes return to the straight edges).
        transfer::QuadratureStates        transferred;
        const transfer::QuadratureStates *states = &old_states;
        if (parameters.remesh &&
            !(same_cells && parameters.element != ElementType::tri6))
          {
            transferred.tensor_kinds = old_states.tensor_kinds;
            transferred.scalar_kinds = old_states.scalar_kinds;
            transferred.positions    = quadrature_points(nullptr);
            // The quadrature points of a kept cell are those of its
            // previous self (canonical cells keep their vertex order).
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
            states = &transferred;
          }
        unpack_history(*states, s.history);
        for (const auto &h : s.history)
          if (!(determinant(h.F_history) > 0))
            throw StepFailure("the transferred history has det F <= 0");
      }

      s.solution.reinit(n_dofs);
      if (parameters.element == ElementType::p1p1)
        for (unsigned int p = 0; p < cloud.size(); ++p)
          if (point_dofs[p][2] != invalid_dof)
            s.solution[point_dofs[p][2]] = cloud.phi[p];
      s.old_solution = s.solution;
      s.velocity.reinit(n_dofs);
      nodal_to_dofs(cloud.velocity, s.velocity);
      return statistics;
    }


    std::vector<double>
    PFEMSolid::nodal_plastic_strain() const
    {
      // eps_p of the accepted step waits in old_states (see pack_history()),
      // one value per quadrature point of the previous mesh; cells are averaged
      // over their (equally weighted) points. A hyperelastic material has eps_p
      // = 0 everywhere.
      if (old_states.n_scalars() == 0)
        return std::vector<double>(state->cloud.size(), 0.0);
      const unsigned int  n_q       = quadrature.size();
      const unsigned int  n_scalars = old_states.n_scalars();
      std::vector<double> cell_values(state->mesh.cells.size(), 0.0);
      for (std::size_t c = 0; c < cell_values.size(); ++c)
        {
          for (unsigned int q = 0; q < n_q; ++q)
            cell_values[c] +=
              old_states.scalars[(c * n_q + q) * n_scalars + plastic_strain];
          cell_values[c] /= n_q;
        }
      return remeshing::volume_weighted_nodal_average(state->cloud.X,
                                                      state->mesh,
                                                      cell_values);
    }


    void
    PFEMSolid::write_contact(const unsigned int index) const
    {
      const auto &cloud    = state->cloud;
      const auto  position = [&](const unsigned int p) {
        dealii::Point<2> x = cloud.X[p];
        for (unsigned int c = 0; c < 2; ++c)
          x[c] += state->solution[point_dofs[p][c]];
        return x;
      };
      const auto file = [&](const std::string &kind) {
        std::ostringstream name;
        name << parameters.output_directory << "/contact-" << kind << '-'
             << std::setw(5) << std::setfill('0') << index << ".csv";
        return std::ofstream(name.str());
      };

      std::ofstream elements = file("elements");
      elements << std::setprecision(10)
               << "x,y,pressure,normal_gap,tangential_gap,status,base_body,"
                  "opposite_body\n";
      // The same per element, as triangles in the current placement for
      // ParaView (contact-NNNNN.vtu, series contact.pvd): one patch per
      // element, its values constant over it. An element whose base body is
      // its opposite body is a self-contact element (4.3.5).
      const std::vector<std::string>                names = {"pressure",
                                                             "normal_gap",
                                                             "tangential_gap",
                                                             "status",
                                                             "base_body",
                                                             "opposite_body"};
      std::vector<dealii::DataOutBase::Patch<2, 2>> patches;
      for (unsigned int k = 0; k < contact->n_elements(); ++k)
        {
          const auto &nodes  = contact->contact_mesh().cells[k].nodes;
          const auto  middle = position(nodes[0]) +
                              0.5 * (position(nodes[1]) - position(nodes[0]));
          const auto                 &q      = contact->quantities(k);
          const std::array<double, 6> values = {
            {-q.normal_multiplier,
             q.normal_gap,
             q.tangential_gap,
             static_cast<double>(contact->status(k)),
             static_cast<double>(cloud.group[nodes[0]]),
             static_cast<double>(cloud.group[nodes[2]])}};
          elements << middle[0] << ',' << middle[1] << ',' << values[0] << ','
                   << values[1] << ',' << values[2] << ','
                   << static_cast<int>(contact->status(k)) << ','
                   << cloud.group[nodes[0]] << ',' << cloud.group[nodes[2]]
                   << '\n';

          dealii::DataOutBase::Patch<2, 2> patch;
          patch.reference_cell = dealii::ReferenceCells::Triangle;
          patch.n_subdivisions = 1;
          for (unsigned int v = 0; v < 3; ++v)
            patch.vertices[v] = position(nodes[v]);
          patch.data.reinit(names.size(), 3);
          for (unsigned int d = 0; d < names.size(); ++d)
            for (unsigned int v = 0; v < 3; ++v)
              patch.data(d, v) = values[d];
          patch.patch_index = k;
          patches.push_back(patch);
        }
      {
        std::ostringstream name;
        name << "contact-" << std::setw(5) << std::setfill('0') << index
             << ".vtu";
        std::ofstream vtu(parameters.output_directory + "/" + name.str());
        dealii::DataOutBase::write_vtu(
          patches, names, {}, dealii::DataOutBase::VtkFlags(), vtu);
      }

      // The contact force on each boundary point, and as a pressure: its
      // component along the outward normal (mean of the adjacent boundary
      // edges') over half the adjacent edges' length.
      std::vector<dealii::Tensor<1, 2>> normal(cloud.size());
      std::vector<double>               length(cloud.size(), 0.0);
      for (const auto &[a, b] : state->mesh.boundary_edges)
        {
          const dealii::Tensor<1, 2> t = position(b) - position(a);
          const dealii::Tensor<1, 2> n({t[1], -t[0]});
          for (const unsigned int p : {a, b})
            {
              normal[p] += n / t.norm();
              length[p] += 0.5 * t.norm();
            }
        }
      std::ofstream nodes = file("nodes");
      nodes << std::setprecision(10)
            << "x,y,force_x,force_y,pressure,shear,body\n";
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (length[p] == 0.0 || point_dofs[p][0] == invalid_dof)
            continue;
          const dealii::Tensor<1, 2> f({contact_forces[point_dofs[p][0]],
                                        contact_forces[point_dofs[p][1]]});
          if (f.norm() == 0.0)
            continue;
          const auto                 x = position(p);
          const dealii::Tensor<1, 2> n = normal[p] / normal[p].norm();
          nodes << x[0] << ',' << x[1] << ',' << -f[0] << ',' << -f[1] << ','
                << f * n / length[p] << ','
                << (f[0] * n[1] - f[1] * n[0]) / length[p] << ','
                << cloud.group[p] << '\n';
        }
    }


    void
    PFEMSolid::write_vtu(const unsigned int index)
    {
      using namespace dealii;
      TimerOutput::Scope timer(computing_timer, "output");
      auto              &s = *state;

      // Total displacement from B_0 (and phi for P1P1).
      Vector<double> total = s.solution;
      Vector<double> mesh_displacement(n_dofs);
      nodal_to_dofs(s.cloud.u, mesh_displacement);
      for (unsigned int i = 0; i < total.size(); ++i)
        if (dof_is_displacement[i])
          total[i] += mesh_displacement[i];

      const std::size_t n_cells = s.mesh.cells.size();
      Vector<double>    pressure(n_cells), volume_ratio(n_cells),
        von_mises(n_cells), plastic_strain(n_cells), deviatoric_mandel(n_cells);
      for_each_cell([&](const CellGeometry &geometry,
                        const LocalValues  &local) {
        const CellResults r = kernel_of(local.cell_index)
                                .cell_results(geometry, local.history, local.d);
        pressure[local.cell_index]          = r.pressure;
        volume_ratio[local.cell_index]      = r.J;
        von_mises[local.cell_index]         = r.von_mises;
        plastic_strain[local.cell_index]    = r.plastic_strain;
        deviatoric_mandel[local.cell_index] = r.deviatoric_mandel;
      });

      std::vector<std::string> names(2, "displacement");
      std::vector<DataComponentInterpretation::DataComponentInterpretation>
        interpretation(
          2, DataComponentInterpretation::component_is_part_of_vector);
      if (parameters.element == ElementType::p1p1)
        {
          names.push_back("phi");
          interpretation.push_back(
            DataComponentInterpretation::component_is_scalar);
        }
      build_dof_handler();
      DataOut<2> data_out;
      data_out.attach_dof_handler(dof_handler);
      data_out.add_data_vector(total,
                               names,
                               DataOut<2>::type_dof_data,
                               interpretation);
      data_out.add_data_vector(pressure,
                               "pressure",
                               DataOut<2>::type_cell_data);
      data_out.add_data_vector(volume_ratio, "J", DataOut<2>::type_cell_data);
      data_out.add_data_vector(von_mises,
                               "von_Mises",
                               DataOut<2>::type_cell_data);
      if (plastic())
        {
          data_out.add_data_vector(plastic_strain,
                                   "plastic_strain",
                                   DataOut<2>::type_cell_data);
          data_out.add_data_vector(deviatoric_mandel,
                                   "dev_Mandel_norm",
                                   DataOut<2>::type_cell_data);
        }
      data_out.build_patches(mapping,
                             parameters.element == ElementType::tri6 ? 2 : 1);

      std::ostringstream name;
      name << "solution-" << std::setw(5) << std::setfill('0') << index
           << ".vtu";
      std::ofstream file(parameters.output_directory + "/" + name.str());
      data_out.write_vtu(file);
      s.vtu_records.emplace_back(s.time, name.str());
      std::ofstream pvd(parameters.output_directory + "/solution.pvd");
      DataOutBase::write_pvd_record(pvd, s.vtu_records);
      if (contact)
        {
          // The contact elements of the same output steps (write_contact()
          // has written them; the initial output has none).
          std::vector<std::pair<double, std::string>> contact_records;
          for (const auto &[time, solution_name] : s.vtu_records)
            {
              const std::string contact_name =
                "contact-" +
                solution_name.substr(std::string("solution-").size());
              if (std::filesystem::exists(parameters.output_directory + "/" +
                                          contact_name))
                contact_records.emplace_back(time, contact_name);
            }
          std::ofstream contact_pvd(parameters.output_directory +
                                    "/contact.pvd");
          DataOutBase::write_pvd_record(contact_pvd, contact_records);
        }
    }
  } // namespace solid
} // namespace surfin
