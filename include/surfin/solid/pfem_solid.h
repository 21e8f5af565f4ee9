#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/material_separation.h>
#include <surfin/remeshing/point_adaptivity.h>
#include <surfin/solid/contact_family.h>
#include <surfin/solid/element_kernel.h>
#include <surfin/solid/scene.h>
#include <surfin/solid/sparse_lu.h>
#include <surfin/solid/time_loop.h>
#include <surfin/transfer/state_transfer.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /// Everything a run needs from the .prm, read and checked before step 1.
    struct PFEMSolidParameters : RunOutputParameters
    {
      // Discretisation.
      ElementType element                   = ElementType::p1p1;
      bool        remesh                    = true;
      std::string stabilisation_factor_text = "K/10";
      /// alpha_s^phi of (4.7), or 0 for K/10 of each body's material.
      double stabilisation_factor = 0.0;
      // Material and loads.
      materials::SolidMaterialParameters material;
      bool                               body_1_own_material = false;
      materials::SolidMaterialParameters body_1_material;
      double                             density = 1.0e-3;
      bool                               inertia = false;
      dealii::Tensor<1, 2>               body_force;
      // Time stepping.
      double       end_time          = 200.0;
      double       output_interval   = 1.0;
      double       initial_time_step = 1.0;
      double       minimum_time_step = 1.0e-6;
      unsigned int stop_after_steps  = 0;
      /// Steps in a row with few Newton iterations after which dt doubles
      /// (0: only at output times).
      unsigned int growth_after_easy_steps = 0;
      // Newton.
      unsigned int max_newton_iterations = 20;
      double       relative_tolerance    = 1e-8;
      double       absolute_tolerance    = 1e-11;
      bool         verbose_newton        = false;
      bool         velocity_predictor    = false;
      unsigned int gmres_iterations      = 10;
      double       gmres_tolerance       = 1e-10;
      // Remeshing and transfer.
      remeshing::AlphaShapeParameters alpha_shape;
      /// The candidates of each body's CDT: the triangles inside its
      /// previous boundary, or the whole convex hull (the thesis' CDT).
      remeshing::MeshRegion mesh_region =
        remeshing::MeshRegion::inside_constraints;
      /// Boundary refinement (4.3.2, Algorithm 2) after the alpha shape.
      bool boundary_refinement = true;
      /// The box the scene models: parts of bodies outside it are removed.
      std::array<double, 2> cut_out_x_range = {
        {-std::numeric_limits<double>::infinity(),
         std::numeric_limits<double>::infinity()}};
      std::array<double, 2>                   cut_out_y_range = cut_out_x_range;
      remeshing::MaterialSeparationParameters material_separation;
      remeshing::PointAdaptivityParameters    point_adaptivity;
      transfer::TransferParameters            transfer;
      // Contact between the bodies.
      ContactParameters contact;

      /// The material of body @p body (points of that group).
      const materials::SolidMaterialParameters &
      material_of(const unsigned int body) const;
      /// alpha_s^phi of (4.7) for body @p body.
      double
      stabilisation_factor_of(const unsigned int body) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// Key results of a run (written to summary.json, used by tests).
    struct RunSummary
    {
      double       final_time             = 0.0;
      double       final_reaction_force   = 0.0;
      double       final_reaction_force_x = 0.0;
      double       final_monitor_uy       = 0.0;
      unsigned int n_steps                = 0;
      unsigned int n_rollbacks            = 0;
      unsigned int n_newton_iterations    = 0;
      /// Contact statuses that the Newton iterations corrected, summed over
      /// the steps (the misses of the first iteration's active set).
      unsigned int n_contact_corrections = 0;
      bool         completed             = false;
      /// "end time reached", "stop after steps", "time step below the
      /// minimum", or the signal that stopped the run ("SIGTERM").
      std::string stop_reason;
      /// Connected parts of the final mesh (a body that separated counts
      /// twice).
      unsigned int n_parts = 0;
      /// The contact of the last step (contact runs only).
      ContactStatistics contact;
      /// The events of the run, in the order of event_names: the first
      /// step with an active contact element (contact closure), with a cell
      /// removed by the reduced alpha of the material separation (crack
      /// initiation), with more connected parts of at least 1 % of the
      /// cells than bodies (separation), and with an active contact element
      /// between two points of one body (self-contact, 4.3.5: the faces of a
      /// crack or a separated chip touching its base); step 0 where it did
      /// not happen.
      static constexpr std::array<const char *, 4> event_names = {
        {"contact_closure", "crack_initiation", "separation", "self_contact"}};
      std::array<unsigned int, event_names.size()> event_steps = {};
      std::array<double, event_names.size()>       event_times = {};
      /// Steps and wall time of the time loop of this invocation.
      unsigned int steps_this_run = 0;
      double       loop_wall_time = 0.0;
    };

    /**
     * The 2d updated-Lagrangian solid of sections 2.2 and 4.1, run as plain
     * FEM (a total-Lagrangian solve on the fixed initial mesh) or as PFEM
     * (the mesh is regenerated from the points after every step:
     * constrained Delaunay + alpha shape, state transfer to the new
     * quadrature points). Elements TRI3, TRI6, P1P1; implicit Euler
     * dynamics or quasi-statics; Newton with the exact tangent; adaptive
     * time steps with rollback to the last good state; restart files.
     */
    class PFEMSolid
    {
    public:
      /// Declares all parameters of the application (scene included).
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Parse and check all parameters; throws InputError before any work.
      explicit PFEMSolid(dealii::ParameterHandler &prm);
      ~PFEMSolid();

      /// Run the scene to its end time (or resume it); writes all output.
      RunSummary
      run();

      /// Final placements X_n of the points (for tests).
      const remeshing::PointCloud &
      point_cloud() const;

    private:
      /**
       * Everything that defines the run at the start of a step: a rollback
       * copies it back, a restart file stores it. The mesh, dofs and matrices
       * are rebuilt from it deterministically.
       */
      struct State
      {
        double       time             = 0.0;
        double       dt               = 0.0;
        double       next_output_time = 0.0;
        unsigned int step             = 0;
        unsigned int output_index     = 0;
        unsigned int n_rollbacks      = 0;
        unsigned int n_newton         = 0;
        /// Contact statuses corrected by the Newton iterations, summed over
        /// the steps (ContactStatistics::n_corrected).
        unsigned int n_contact_corrections = 0;
        /// Steps in a row with fewer than 6 Newton iterations since dt last
        /// changed.
        unsigned int n_easy_steps     = 0;
        double       reaction_force   = 0.0;
        double       reaction_force_x = 0.0;
        double       monitor_uy       = 0.0;
        /// Step and time of the first contact closure, crack initiation,
        /// separation and self-contact (step 0: not yet), see
        /// RunSummary::event_names.
        std::array<unsigned int, RunSummary::event_names.size()> event_steps =
          {};
        std::array<double, RunSummary::event_names.size()> event_times = {};

        remeshing::PointCloud          cloud;
        remeshing::Mesh                mesh;
        std::vector<QuadratureHistory> history;
        /// Unknowns measured from the mesh configuration: Delta u (PFEM) or u
        /// (FEM), and phi (P1P1); now and at t_n; velocity at t_n.
        dealii::Vector<double> solution, old_solution, velocity;

        std::string                                 csv_rows;
        std::vector<std::pair<double, std::string>> vtu_records;
      };

      PFEMSolidParameters       parameters;
      dealii::ParameterHandler &prm;
      std::unique_ptr<Scene>    scene;
      /// The element kernel of body 0 and of body 1 (the same law unless
      /// body 1 has its own material).
      std::array<std::unique_ptr<ElementKernel>, 2> kernels;
      /// The kernel of cell @p cell of the mesh in state.
      const ElementKernel &
      kernel_of(const unsigned int cell) const;
      /// Whether a body's material has plastic history.
      bool
      plastic() const;
      /// The contact domain elements of the step (if contact is enabled).
      std::unique_ptr<ContactFamily> contact;
      /// Its state at the end of the last converged step (not in the restart
      /// file: a resumed run reports it from its first step on).
      ContactStatistics contact_statistics;

      // The finite element space on the mesh of the current step (state
      // holds the cells and points).
      std::unique_ptr<dealii::FESystem<2>> fe;
      dealii::MappingFE<2>                 mapping;
      dealii::Quadrature<2>                quadrature;
      dealii::types::global_dof_index      n_dofs = 0;
      /// The dofs of cell k: cell_dof_indices[k * dofs per cell + i].
      std::vector<dealii::types::global_dof_index> cell_dof_indices;
      /// The mesh as deal.II objects, and whether they are those of the mesh
      /// in state. TRI3 and P1P1 (unknowns at points only) need them only for
      /// the output; TRI6 for its mid-edge dofs.
      dealii::Triangulation<2> triangulation;
      dealii::DoFHandler<2>    dof_handler;
      bool                     dof_handler_current = false;
      /// Shape functions and JxW on the mesh B_n of the step, and whether
      /// they belong to the present vertex positions.
      CellGeometryTable                 cell_geometry;
      bool                              cell_geometry_valid = false;
      dealii::AffineConstraints<double> constraints;
      dealii::SparsityPattern           sparsity_pattern;
      dealii::SparseMatrix<double>      system_matrix;
      /**
       * For each cell without constrained dofs, the positions of its cell
       * matrix entries (row by row) in the value array of system_matrix, so
       * that assemble() adds them without searching the sparsity pattern;
       * invalid for the other cells.
       */
      std::vector<unsigned int> cell_matrix_entries;
      /// Factors of a tangent (its symbolic analysis lives as long as the
      /// sparsity pattern), the preconditioner of GMRES until refreshed.
      SparseLU tangent_lu;
      /// Whether tangent_lu holds factors of a tangent with the present
      /// numbering of the unknowns.
      bool tangent_lu_valid = false;
      /// Per point: whether a remesh since tangent_lu was factorised made a
      /// new cell with it. There the factors fit the tangent worst.
      std::vector<bool> remeshed_since_factorisation;
      /// Per block (u, phi) r_1 / r_0^2 of the first Newton iteration of the
      /// last step (0: unknown), which sets the GMRES tolerance of the next
      /// step's first iteration. Forgotten with the LU factors after a
      /// restart file and a rollback.
      std::array<double, 2>  quadratic_rate = {{0.0, 0.0}};
      dealii::Vector<double> system_rhs;
      /// The element residuals of the last assembly summed without the
      /// constraints (internal and inertia forces per dof).
      dealii::Vector<double> internal_forces;
      /// The part of internal_forces of the contact elements.
      dealii::Vector<double> contact_forces;
      /// Dof of component c at point p (invalid where p is in no cell).
      std::vector<std::array<dealii::types::global_dof_index, 3>> point_dofs;
      /// The points whose reactions are summed (the scene's reaction tag).
      std::vector<unsigned int> reaction_points;
      /// Points of the left and right side edges that are periodic images,
      /// {left, right} (scenes with periodic sides).
      std::vector<std::array<unsigned int, 2>> periodic_pairs;
      unsigned int monitor_point = dealii::numbers::invalid_unsigned_int;

      // The state of the run: what a rollback or restart restores.
      std::unique_ptr<State> state;

      dealii::TimerOutput computing_timer;

      /// Mid-edge dof and its two corner dofs of a TRI6 constraint (4.1).
      std::vector<std::array<dealii::types::global_dof_index, 3>>
        midpoint_constraints;
      /// Whether a dof is a displacement (else phi of P1P1).
      std::vector<bool> dof_is_displacement;
      /// History at the old quadrature points of the step just accepted,
      /// waiting for the transfer to the new mesh (PFEM).
      transfer::QuadratureStates old_states;

      /// A cell's dofs, the local values of the unknowns now and at t_n and
      /// of the velocity, and its quadrature-point history.
      struct LocalValues
      {
        std::vector<dealii::types::global_dof_index>   dofs;
        dealii::Vector<double>                         d, d_old, velocity;
        std::vector<QuadratureHistory>::const_iterator history;
        unsigned int                                   cell_index = 0;
      };
      /// The geometry of a cell on the present vertex positions (evaluated
      /// for all cells at the first call after they moved).
      CellGeometry
      cell_geometry_of(const unsigned int active_cell_index);
      /// Call @p action for every cell with its geometry and local values.
      void
      for_each_cell(const std::function<void(const CellGeometry &,
                                             const LocalValues &)> &action);

      /// The first mesh of the seed points @p cloud (CDT + alpha shape per
      /// body), with d_avg of the points; an InputError where the alpha shape
      /// rejects every triangle or bodies overlap.
      remeshing::Mesh
      initial_mesh(remeshing::PointCloud &cloud) const;
      /// Seed points, first alpha-shape mesh, zero history.
      void
      create_initial_state();
      /// Whether all unknowns live at the points (TRI3, P1P1).
      bool
      vertex_dofs_only() const;
      /// Dofs, constraints structure and matrix of the mesh in state; the
      /// contact mesh too unless @p contact_mesh_current (remesh() made it
      /// for this mesh already).
      void
      setup_system(const bool contact_mesh_current = false);
      /// The contact mesh of the mesh in state (timed as "contact mesh", a
      /// part of "remeshing" in a remesh); whether the couplings changed.
      bool
      rebuild_contact_mesh();
      /// Triangulation and dof_handler of the mesh in state, unless current;
      /// unknowns at points are numbered as in point_dofs.
      void
      build_dof_handler();
      /// The mesh to the placements of the points, for a mesh with the same
      /// cells in the same order: dofs, constraints structure and matrix
      /// stay valid.
      void
      move_vertices();
      double
      load_factor(const double time) const;
      /// Dirichlet conditions of the points and (4.1), with the part of the
      /// prescribed values the solution still misses as inhomogeneity;
      /// returns the largest missing part.
      double
      make_constraints(const double time);
      /// Condensed Newton system; returns the residual norms of the
      /// displacement and the phi blocks. The phi equations of the system
      /// (not of the norms) are weighted by phi_weight().
      std::array<double, 2>
      assemble(const double time, const double dt, const bool with_matrix);
      /// Add the contact domain elements to the system (and the internal
      /// forces) of assemble().
      void
      assemble_contact(const bool with_matrix);
      /// The displacement (and phi) of a point in @p unknowns (the solution
      /// or the solution at t_n).
      ContactFamily::PointValues
      point_values(const dealii::Vector<double> &unknowns) const;
      /// The contact statuses of the first Newton iteration of a step of
      /// length @p dt by the prediction (4.47).
      void
      predict_contact_statuses(const double dt);
      /// The rate of the cells' stress over the step of length @p dt just
      /// converged (at its start history), averaged to the points: the
      /// traction history of the contact prediction.
      std::vector<dealii::SymmetricTensor<2, 2>>
      nodal_stress_rate(const double dt) const;
      /**
       * Weight of the phi equations in the linear system: GMRES measures
       * the residual in the Euclidean norm of both blocks together, and the
       * phi equations (a volume) are two orders of magnitude smaller than
       * the force equations, so a tolerance on the sum would not see them;
       * weighted with the bulk modulus they are forces too. The weight is
       * constant, so reused LU factors are those of the same weighted
       * system.
       */
      double
      phi_weight() const;
      /// Drop the reused LU factors and the last step's convergence rate,
      /// what the linear solves carry over from earlier steps: after a
      /// restart file (a run resumed from it has neither, and the
      /// uninterrupted run must solve as it does) and after a rollback.
      void
      forget_solver_history();
      /// The unknowns of the cells touching a point remeshed since the
      /// factorisation: the patch on which PatchCorrectedLU corrects it.
      std::vector<dealii::types::global_dof_index>
      factorisation_patch() const;
      /// Newton iterations of one step; throws StepFailure.
      unsigned int
      solve_step(const double time, const double dt);
      /// Velocity, and for PFEM history update and point motion.
      void
      accept_step(const double dt);
      /**
       * Whether the mesh follows the points (updated Lagrangian). Always for
       * PFEM; for FEM with TRI3 and P1P1 too (on the initial connectivity:
       * for P1P1 the history F~_n of (4.5) exists only in the updated form);
       * FEM with TRI6 is total Lagrangian on the initial mesh, so that its
       * mid-edge nodes stay where the solution puts them.
       */
      bool
      moves_mesh() const
      {
        return parameters.remesh || parameters.element != ElementType::tri6;
      }
      /// The mesh of the moved points with the state on it: PFEM regenerates
      /// it (constrained Delaunay + alpha shape) and transfers the history;
      /// FEM keeps the connectivity. With point adaptivity, points are
      /// inserted and removed first (Algorithm 1).
      struct RemeshStatistics
      {
        /// Cells not present in the previous mesh.
        unsigned int n_changed_cells = 0;
        unsigned int n_inserted      = 0;
        unsigned int n_removed       = 0;
        /// Cells that the plain alpha test keeps and the reduced alpha of
        /// the material separation removes (4.3.3).
        unsigned int n_separated_cells = 0;
        /// Cells of parts that have left the cut-out and were removed.
        unsigned int n_left_cells = 0;
      };
      RemeshStatistics
      remesh();
      /// The smoothed plastic strain per point of the accepted step (4.3.1),
      /// zero for a hyperelastic material.
      std::vector<double>
      nodal_plastic_strain() const;
      /// Positions of the quadrature points, moved by @p displacement if given.
      std::vector<dealii::Point<2>>
      quadrature_points(const dealii::Vector<double> *displacement);
      /// Whether one of the dofs of @p cell is constrained.
      bool
      has_constrained_dof(const unsigned int cell) const;
      /// Values per point into the displacement dofs (TRI6 mid-edge nodes:
      /// mean of the edge's end points).
      void
      nodal_to_dofs(const std::vector<remeshing::Vector2> &values,
                    dealii::Vector<double>                &vector) const;
      /// Component @p component (0: x, 1: y) of the reaction on the
      /// reaction points at the converged solution (from the last assembly
      /// of solve_step()).
      double
      reaction_force(const unsigned int component) const;
      double
      monitor_displacement() const;
      void
      write_vtu(const unsigned int index);
      /**
       * contact-elements-<index>.csv: per contact element of the converged
       * step the present midpoint of its base side, the multiplier as a
       * pressure -lambda_N, the gaps (g_N)_3 and (g_T)_3, the status (0
       * inactive, 1 stick, 2 slip) and the body of the base side.
       * contact-nodes-<index>.csv: per boundary point with a contact force
       * its position, the force on it, the contact pressure (the force
       * along the inward normal over the point's share of the boundary)
       * and the shear traction (the force along the boundary, which runs
       * with the body on its left, over the same share).
       * Each element carries half of its base side's traction ((4.38): the
       * contact domain is covered by the elements of both bodies), so the
       * pressure of the interface is that of the nodal forces, not an
       * element's -lambda_N.
       */
      void
      write_contact(const unsigned int index) const;
      /**
       * The state in restart.bin; with @p with_solver_history also what the
       * linear solves carry over from earlier steps (reused LU factors, as
       * the matrix they factorise, and convergence rates), for a run that
       * stops between restart files (a signal, "stop after steps") and must
       * go on when resumed as if it had not stopped.
       */
      void
      write_restart(const bool with_solver_history) const;
      /// The state (and solver history) of restart.bin, and the system on
      /// its mesh.
      void
      read_restart();
      void
      write_summary(const RunSummary &summary) const;
    };
  } // namespace solid
} // namespace surfin
