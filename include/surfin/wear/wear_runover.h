#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <surfin/materials/friction_law.h>
#include <surfin/materials/solid_material.h>
#include <surfin/solid/fbar_element.h>
#include <surfin/solid/tangent_solver.h>
#include <surfin/wear/elastic_tool.h>
#include <surfin/wear/rigid_surface_contact.h>
#include <surfin/wear/tool_surface.h>

#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace surfin
{
  namespace wear
  {
    /// The Archard laws of (3.10): dissipation-based with K, or
    /// pressure-based with K~ = mu K.
    enum class ArchardLaw
    {
      dissipation,
      pressure
    };

    struct WearRunoverParameters
    {
      ToolSurfaceParameters tool;
      ToolModelParameters   tool_model;

      // sheet
      double                             element_size           = 0.01;
      double                             contact_element_factor = 0.8;
      double                             top_element_factor     = 3.0;
      double                             height_factor          = 0.75;
      double                             rezoning_strain        = 0.5;
      materials::SolidMaterialParameters material;

      // contact
      materials::FrictionLaw friction;
      double                 penalty_factor        = 10.0;
      double                 penetration_tolerance = 1e-3;
      unsigned int           max_uzawa_iterations  = 10;
      unsigned int           contact_points        = 3;

      // load
      double       contact_pressure     = 250.0;
      double       closing_displacement = 2e-4;
      unsigned int load_increments      = 4;
      double       drag_velocity        = 0.01;
      bool         top_fixed_in_z       = false;
      double       drag_periods         = 2.0;
      double       drag_increment       = 0.5;
      double       average_from         = 1.0;
      double       average_to           = 2.0;

      // wear
      ArchardLaw   archard_law             = ArchardLaw::dissipation;
      double       wear_coefficient        = 1e-9;
      double       maximum_depth_ratio     = 0.02;
      double       target_cycles           = 300000.0;
      double       max_cycles_per_passover = 0.0;
      bool         periodic_tool_wear      = false;
      unsigned int max_passovers           = 1000;
      double       grid_spacing_factor     = 0.5;

      // solver
      unsigned int max_newton_iterations = 25;
      double       force_tolerance       = 1e-10;
      unsigned int max_cutbacks          = 6;
      /// Empty: automatic (chosen by the dimension and the unknowns).
      std::optional<solid::TangentSolver::Method> linear_solver;
      /// 0: the method's default.
      unsigned int gmres_iterations = 0;
      double       gmres_tolerance  = 1e-8;

      // output
      std::string  output_directory     = "output/wear_runover";
      unsigned int sheet_vtu_every      = 0;
      bool         print_timing         = true;
      bool         resume               = false;
      unsigned int stop_after_passovers = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm, const int dim);
    };

    /// The effective friction and wear of one passover.
    struct PassoverResult
    {
      unsigned int passover        = 0;
      double       cycles_before   = 0.0;
      double       upscaling       = 0.0;
      double       mu_x            = 0.0;
      double       mu_z            = 0.0;
      double       mu_res          = 0.0;
      double       alpha_res       = 0.0;
      double       friction_factor = 0.0;
      /// Largest depth one cycle of this passover wears, and the largest
      /// accumulated depth after its geometry update.
      double max_depth_per_cycle = 0.0;
      double max_wear_depth      = 0.0;
      /// Worn volume of one cycle: summed over the contact contributions,
      /// and as deposited on the tool's grid (equal up to round-off).
      double volume_per_cycle      = 0.0;
      double grid_volume_per_cycle = 0.0;
      /// Sum over the increments of F_T . s and F_N |s|: F_T the reaction
      /// of the dragged top, F_N the normal force, s the mean slip of the
      /// contact surface in the increment.
      double drag_work      = 0.0;
      double normal_sliding = 0.0;
      /// Mean over the averaging window of F_x from the top's reaction
      /// (instead of the contact tractions).
      double       mu_x_reaction = 0.0;
      unsigned int increments = 0, newton_iterations = 0, cutbacks = 0;
      /// Rezones of the sheet during the drag ('sheet/rezoning strain').
      unsigned int rezones = 0;
      /// Largest penetration of an accepted increment (mm).
      double max_penetration = 0.0;
    };

    /**
     * The wear runover of thesis chapter 3: a periodic cut-out of the
     * sheet (lambda x 0.75 lambda, x lambda_lat in 3d; Q1 F-bar,
     * finite-strain J2) pressed on a rigid microstructured tool by F_ext
     * and dragged over it by two periods; the effective friction from the
     * reaction forces (3.18), (3.22); Archard wear on the tool (3.10),
     * (3.33) accumulated over the passover, upscaled by M (3.34) and applied
     * to the tool (3.3); passovers repeat until the target cycle count.
     *
     * One passover, in the order of section 3.3:
     *  1. close the contact with a small downward displacement of the top,
     *  2. apply F_ext on the master unknown that carries the top's u_y,
     *  3. drag the top in x at constant velocity, with cut-back of the
     *     increment where Newton fails.
     * Each increment: Newton with the exact tangent, inside Uzawa
     * iterations of the contact multipliers until the penetration is below
     * its tolerance.
     *
     * On several MPI processes the sheet is a
     * parallel::distributed::Triangulation (p4est; its coarse mesh is the
     * mesh, periodic in x and z): each process assembles the cells p4est
     * gives it and the contact points on their bottom faces, and keeps the
     * F-bar data of those cells only; the tangent is one Trilinos matrix
     * distributed by rows, solved by GMRES with AMG. The displacement
     * vectors, the residual and the tool with its wear grid stay replicated
     * (a few numbers per unknown): the residual, the forces and the worn
     * volumes are summed over the processes and the Newton update is
     * gathered, so every decision (Newton, line search, cut-back,
     * rezoning) is taken alike on every process. A rezone gathers the
     * current vertices and the states of all cells.
     */
    template <int dim>
    class WearRunover
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// @p communicator: the processes that share the run.
      WearRunover(dealii::ParameterHandler &prm,
                  const MPI_Comm            communicator = MPI_COMM_WORLD);

      /// Passovers until the target cycle count; returns their results.
      std::vector<PassoverResult>
      run();

      const ToolSurface<dim> &
      tool() const
      {
        return *tool_surface;
      }

      /// The sheet's number of cells and unknowns.
      unsigned int
      n_cells() const
      {
        return triangulation->n_active_cells();
      }
      unsigned int
      n_dofs() const
      {
        return dof_handler.n_dofs();
      }

      /// Largest difference between the displacements of paired periodic
      /// unknowns in the last solution (zero up to round-off).
      double
      periodicity_mismatch() const;

      /// The surface deflection of the elastic tool at its grid nodes in the
      /// last accepted increment (empty for the rigid tool).
      const std::vector<double> &
      tool_deflection() const
      {
        return accepted_deflection;
      }

      /// The contact pressure at each contact point of this process after
      /// the last accepted increment (zero where the contact is open).
      std::vector<double>
      contact_pressures() const;

    private:
      WearRunoverParameters     parameters;
      dealii::ParameterHandler &prm;

      const MPI_Comm     communicator;
      const unsigned int n_processes, this_process;
      /// The rows of the distributed tangent this process owns, and the
      /// unknowns of its cells and their neighbours (all of them on one
      /// process).
      dealii::IndexSet locally_owned_dofs, locally_relevant_dofs;
      bool
      distributed() const
      {
        return n_processes > 1;
      }
      bool
      is_root() const
      {
        return this_process == 0;
      }

      std::unique_ptr<ToolSurface<dim>>         tool_surface;
      std::unique_ptr<materials::SolidMaterial> material;
      std::unique_ptr<solid::FBarElement<dim>>  element;
      std::unique_ptr<RigidSurfaceContact<dim>> contact;
      /// The deformable tool (b), null for the rigid tool (a); the surface
      /// deflection of the accepted and the trial increment.
      std::unique_ptr<ElasticTool<dim>> elastic_tool;
      std::vector<double>               accepted_deflection, trial_deflection;

      /// The sheet's mesh: serial on one process, p4est's on several.
      std::unique_ptr<dealii::Triangulation<dim>> triangulation;
      /// The vertices of the initial structured mesh: each passover starts
      /// from them, and a rezone puts them, moved with the top, on the
      /// current configuration.
      std::vector<dealii::Point<dim>> initial_vertices;
      bool                            sheet_rezoned = false;
      /// The vertices of make_grid(), and how far initial_vertices lie
      /// below them (periodic tool wear lowers the whole tool).
      std::vector<dealii::Point<dim>> grid_vertices;
      double                          sheet_lowering = 0.0;
      dealii::FESystem<dim>           fe;
      dealii::DoFHandler<dim>         dof_handler;

      /// Periodicity and the tie of the top's u_y to the master (to
      /// distribute a solution); the same with the top's u_x fixed for the
      /// Newton updates under force control, and with the master fixed too
      /// while the contact is closed by a displacement. All built once by
      /// setup_system(); newton_constraints points at the one in use.
      dealii::AffineConstraints<double>        solution_constraints;
      dealii::AffineConstraints<double>        force_control_constraints;
      dealii::AffineConstraints<double>        closing_constraints;
      const dealii::AffineConstraints<double> *newton_constraints = nullptr;
      dealii::types::global_dof_index          master_dof         = 0;
      /// In 3d with the top free in z: the master vertex's u_z, held while
      /// the contact is closed. Until friction acts the sheet's translation
      /// in z has no stiffness; the direct solve lets round-off choose it,
      /// GMRES with reused factors amplifies that round-off into a drift of
      /// the sheet (invalid_dof_index otherwise).
      dealii::types::global_dof_index closing_anchor_dof =
        dealii::numbers::invalid_dof_index;
      /// The top's unknowns of all processes.
      std::vector<dealii::types::global_dof_index> top_x_dofs, top_y_dofs,
        top_z_dofs;
      /// Whether the master is held (closing): its force is then a reaction.
      bool master_fixed = false;
      /// The x and y unknowns among this process' relevant ones.
      std::vector<bool> is_x_dof, is_y_dof;
      std::vector<std::pair<dealii::types::global_dof_index,
                            dealii::types::global_dof_index>>
        periodic_pairs;

      /// The tangent on one process; on several, distributed_system
      /// instead.
      dealii::SparsityPattern      sparsity_pattern;
      dealii::SparseMatrix<double> system_matrix;
      /// The tangent distributed by rows, with its right-hand side and
      /// solution; made only on several processes (Trilinos objects need
      /// MPI).
      struct DistributedSystem
      {
        dealii::TrilinosWrappers::SparseMatrix matrix;
        dealii::TrilinosWrappers::MPI::Vector  rhs, update;
      };
      std::unique_ptr<DistributedSystem> distributed_system;

      /// The contact points: Gauss points of the bottom faces of this
      /// process' cells.
      struct ContactFace
      {
        std::vector<dealii::types::global_dof_index> dofs;
        /// shape[q][i]: value of shape function i (its component) at q.
        std::vector<std::vector<double>> shape;
        std::vector<dealii::Point<dim>>  reference_points;
        std::vector<double>              JxW;
        /// Per contact point, the offsets (in the reference configuration,
        /// along the face) of equally weighted sample points that tile the
        /// point's share of the face: the Gauss weights cut the face into
        /// tributary rectangles. The elastic tool is loaded through them, so
        /// that a uniform traction gives the exact consistent nodal loads on
        /// the tool's grid up to the sampling error. Empty for the rigid
        /// tool.
        std::vector<std::vector<dealii::Tensor<1, dim>>> tributary_offsets;
      };
      std::vector<ContactFace> contact_faces;
      unsigned int             n_contact_points = 0;

      /// The state of the sheet that an accepted increment changes.
      struct SheetState
      {
        dealii::Vector<double>                solution;
        std::vector<materials::PlasticState>  plastic;
        std::vector<ContactPointHistory<dim>> contact;
      };
      SheetState                           accepted, trial;
      std::vector<materials::PlasticState> updated_plastic;
      /// The F-bar shape gradients of this process' cells on the reference
      /// mesh (by active cell index): the sheet is total Lagrangian between
      /// rezones, so they stay.
      std::vector<solid::FBarCellGradients<dim>> cell_gradients;
      /// This process' cells (on one process, all of them).
      std::vector<typename dealii::DoFHandler<dim>::active_cell_iterator>
        own_cells;
      /// What each of own_cells adds to the residual and the tangent in an
      /// assembly.
      struct CellContribution
      {
        std::vector<dealii::types::global_dof_index> dofs;
        dealii::Vector<double>                       r_cell;
        dealii::FullMatrix<double>                   K_cell;
        std::exception_ptr                           failure;
      };
      std::vector<CellContribution> cell_contributions;
      /// The Newton tangent's solves ('solver/linear solver', automatic
      /// resolved).
      solid::TangentSolver::Method linear_solver =
        solid::TangentSolver::Method::klu;
      std::unique_ptr<solid::TangentSolver>  tangent_solver;
      std::vector<ContactPointResponse<dim>> responses;

      /// Forces of the last assembly: the contact force on the sheet and
      /// the reaction on the top's u_x.
      dealii::Tensor<1, dim> contact_force;
      double                 top_reaction_x = 0.0;

      double              period_x = 0.0, period_z = 0.0, area = 0.0;
      double              applied_force = 0.0;
      dealii::TimerOutput computing_timer;

      void
      make_grid();
      void
      setup_system();
      /// What the reference mesh (initial or rezoned) fixes: the contact
      /// points on its bottom faces and the shape gradients of its cells.
      void
      setup_reference_geometry();
      /// The contact points on the bottom faces of the current mesh.
      void
      setup_contact_faces();
      /// The values at the quadrature points of all cells (by active cell
      /// index, then quadrature point) from those of each process' own
      /// cells in @p per_point (collective).
      template <typename T>
      std::vector<T>
      all_cells(const std::vector<T> &per_point) const;
      /// The accepted contact histories of all processes' contact points,
      /// in the order of the processes (collective).
      std::vector<ContactPointHistory<dim>>
      all_contact_histories() const;
      /// The F-bar deformation gradient of the accepted state at the
      /// quadrature points (QGauss(2)) of this process' cells, by active
      /// cell index and then quadrature point (the other cells' are zero).
      std::vector<dealii::Tensor<2, 3>>
      own_deformation_gradients() const;
      /// Largest |F - I| (Frobenius) at a quadrature point of the accepted
      /// state: the deformation since the sheet was last meshed.
      double
      largest_strain() const;
      /// Meshes the accepted state anew on its current configuration (see
      /// 'sheet/rezoning strain') and makes it the reference: displacement
      /// zero, states carried over. False (mesh kept) where the bottom
      /// surface is folded.
      bool
      rezone_sheet();
      void
      make_constraints(const dealii::AffineConstraints<double> &periodicity,
                       dealii::AffineConstraints<double>       &constraints,
                       const bool                               for_updates,
                       const bool fix_master) const;
      /// Adds the displacement field @p u (the solution or a Newton update)
      /// at contact point @p q of @p face to @p value.
      void
      add_value_at_contact_point(const ContactFace            &face,
                                 const unsigned int            q,
                                 const dealii::Vector<double> &u,
                                 dealii::Tensor<1, dim>       &value) const;
      /// Position x = X + u of contact point @p q of @p face in the trial
      /// solution.
      dealii::Point<dim>
      contact_point_position(const ContactFace &face,
                             const unsigned int q) const;
      void
      reset_sheet();
      /// Assembles the residual r = f_int - f_contact - f_ext (condensed
      /// into @p rhs) and, with @p with_matrix, the tangent.
      void
      assemble(const double            force,
               dealii::Vector<double> &rhs,
               const bool              with_matrix);
      /// The longest step s <= 1 along the Newton update @p update at which
      /// no open contact point of the last assembly is predicted (to first
      /// order in its normal) to penetrate the tool deeper than @p
      /// penetration, and no slipping point's trial traction has passed
      /// through its stick cone (RigidSurfaceContact::stick_step()).
      double
      contact_step_limit(const dealii::Vector<double> &update,
                         const double                  penetration) const;
      /// The tributary sample offsets of the contact points of @p face.
      void
      add_tributary_offsets(
        const typename dealii::DoFHandler<dim>::face_iterator &bottom_face,
        ContactFace                                           &face) const;
      /// solve() for the rigid tool; for the elastic tool solve() and the
      /// tool in turn until the surface deflection is converged.
      bool
      solve_with_tool(const double  force,
                      const bool    fix_master,
                      unsigned int &newton_iterations);
      /// Newton (inside Uzawa) for the trial state; false if it fails.
      bool
      solve(const double  force,
            const bool    fix_master,
            unsigned int &newton_iterations);
      PassoverResult
      run_passover(const unsigned int   passover,
                   const double         cycles,
                   std::vector<double> &nodal_volume,
                   std::ostream        &csv);
      void
      accept_increment(std::vector<double> &nodal_volume,
                       double              &volume,
                       PassoverResult      &result);
      /// Collective; the root process writes.
      void
      write_sheet_vtu(const std::string &name) const;
      void
      write_tool(const unsigned int passover) const;
      void
      write_restart(const unsigned int                 passover,
                    const double                       cycles,
                    const std::vector<PassoverResult> &results) const;
      bool
      read_restart(unsigned int                &passover,
                   double                      &cycles,
                   std::vector<PassoverResult> &results);
    };
  } // namespace wear
} // namespace surfin
