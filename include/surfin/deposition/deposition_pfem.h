#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/base/timer.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <surfin/deposition/deposition_scene.h>
#include <surfin/materials/phase_mixture.h>
#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/connection_zone.h>
#include <surfin/remeshing/point_adaptivity.h>
#include <surfin/solid/cell_geometry.h>
#include <surfin/solid/sparse_lu.h>
#include <surfin/solid/thermo_mechanical_element.h>
#include <surfin/solid/time_loop.h>
#include <surfin/thermal/surface_heat_loss.h>
#include <surfin/transfer/state_transfer.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace surfin
{
  namespace deposition
  {
    /// Everything a deposition run needs from the .prm, read and checked
    /// before the first step.
    struct DepositionParameters : solid::RunOutputParameters
    {
      // Model.
      solid::ThermoMechanicalSettings element;
      thermal::SurfaceHeatLoss        plate_heat_loss, stream_heat_loss;
      // Time stepping.
      double end_time        = 2000.0;
      double output_interval = 1.0;
      /// (from time, interval) pairs, increasing in time: the output
      /// interval from that time on.
      std::vector<std::pair<double, double>> output_interval_changes;
      double                                 initial_time_step        = 1e-3;
      double                                 minimum_time_step        = 1e-7;
      double                                 maximum_time_step        = 1.0;
      unsigned int                           easy_newton_iterations   = 4;
      double                                 maximum_step_deformation = 0.0;
      unsigned int                           stop_after_steps         = 0;
      // Newton.
      unsigned int max_newton_iterations  = 15;
      double       relative_tolerance     = 1e-8;
      double       force_tolerance        = 1e-12;
      double       heat_tolerance         = 1e-12;
      double       displacement_tolerance = 1e-12;
      double       temperature_tolerance  = 1e-9;
      // Remeshing and transfer.
      bool                                 remesh = true;
      remeshing::AlphaShapeParameters      alpha_shape;
      remeshing::ConnectionZoneParameters  connection;
      remeshing::PointAdaptivityParameters point_adaptivity;
      transfer::TransferParameters         transfer;
      bool                                 elastic_reference    = true;
      bool                                 carry_elastic_volume = true;
      // Results.
      double wetting_flank       = 0.1;
      double stopped_speed       = 1e-3;
      double solidified_fraction = 1e-4;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// The output interval at @p time.
      double
      output_interval_at(const double time) const;

      /// The steps from @p time to the end time if every step from one
      /// with @p time_step on doubled dt up to the maximum time step and
      /// steps end on output times (from @p next_output_time on): the
      /// fewest steps the run can still take, for the progress line's ETA.
      unsigned int
      steps_to_end(const double time,
                   const double time_step,
                   const double next_output_time) const;
    };

    /// Key results of a deposition run (summary.json; used by tests).
    struct DepositionSummary
    {
      double       final_time = 0.0;
      unsigned int n_steps = 0, n_rollbacks = 0, n_newton_iterations = 0;
      bool         completed = false;
      std::string  stop_reason;
      /// The largest temperature reached anywhere, and when.
      double peak_temperature = 0.0, peak_temperature_time = 0.0;
      /// The largest melt fraction reached anywhere.
      double peak_melt_fraction = 0.0;
      /// End of the deposition stage: the first time after the melt has
      /// moved at which no point moves faster than the stopped speed (-1:
      /// not reached).
      double deposition_end_time = -1.0;
      /// End of the solidification stage: the first time after melting at
      /// which the melt fraction is below the solidified fraction everywhere
      /// (-1: not reached), and the largest temperature then.
      double solidification_end_time           = -1.0;
      double temperature_at_solidification_end = 0.0;
      /// Extent of the stream's points at the end: half width (the largest
      /// x, half model), and height above the plate surface y = 0.
      double bead_half_width = 0.0, bead_height = 0.0;
      /// The wetting angle at the end (degrees, through the bead; -1: no
      /// contact line yet), see bead_wetting_angle().
      double wetting_angle = -1.0;
      /// Mass (g per mm of thickness) of the stream at the start, and at
      /// the end of the stream and of the connection zone (elements that
      /// join plate and stream, stream material): PFEM remeshing does not
      /// conserve mass exactly, and the connection zone adds some.
      double initial_stream_mass = 0.0, stream_mass = 0.0,
             connection_mass = 0.0;
      /// The energy balance (mJ per mm of thickness): the internal energy
      /// (PhaseMixture::internal_energy() over all elements) at the start
      /// and now, and what crossed the boundary up to now: the external
      /// volumetric source put in, convection and radiation took out, and
      /// the fixed temperatures (the heat sink) took out. Without remeshing
      /// changes and mechanical heat, internal - initial = external -
      /// surface loss - sink to the solver tolerance.
      double initial_internal_energy = 0.0, internal_energy = 0.0,
             external_heat = 0.0, surface_heat_loss = 0.0, sink_heat = 0.0;
      unsigned int steps_this_run = 0;
      double       loop_wall_time = 0.0;
    };

    /**
     * The thermo-mechanical PFEM of the deposition (thesis chapter 5): the
     * points carry displacement and temperature; every step solves the
     * monolithic u-theta system (2.9)-(2.30) on the mesh of the step's
     * start with Newton and the exact tangent (solid::ThermoMechanicalElement
     * on the cells, thermal::surface_heat_loss_edge on the boundary edges
     * the alpha shape found), then moves the points and regenerates the
     * mesh: plate and stream together with the connection zone of 5.2, or
     * one body. The history (F_n and the viscous deformation C_v) moves to
     * the new quadrature points by the state transfer. A failed step is
     * retried from the last good state with half the time step.
     *
     * One step, in order:
     *  1. setup_system(): unknowns (u_x, u_y, theta, and phi for P1P1) at
     *     every meshed point,
     *     the Dirichlet conditions of the scene, the matrix;
     *  2. solve_step(): Newton iterations of assemble() and an LU solve;
     *  3. accept_step(): the history at the end of the step, the points
     *     moved with their velocity and temperature;
     *  4. remesh(): the mesh of the moved points, the history transferred;
     *  5. the results of the step (history.csv, VTU at output times,
     *     restart file).
     */
    class DepositionPFEM
    {
    public:
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Parse and check all parameters; throws InputError before any work.
      explicit DepositionPFEM(dealii::ParameterHandler &prm);
      ~DepositionPFEM();

      DepositionSummary
      run();

    private:
      /// What a rollback restores and a restart file stores.
      struct State
      {
        double       time = 0.0, dt = 0.0, next_output_time = 0.0;
        unsigned int step = 0, output_index = 0, n_rollbacks = 0, n_newton = 0;
        DepositionSummary results;
        bool              has_moved = false, has_melted = false;

        remeshing::PointCloud                       cloud;
        remeshing::Mesh                             mesh;
        std::vector<solid::ThermoMechanicalHistory> history;
        std::string                                 csv_rows;
        std::vector<std::pair<double, std::string>> vtu_records;
      };

      DepositionParameters             parameters;
      dealii::ParameterHandler        &prm;
      std::unique_ptr<DepositionScene> scene;
      solid::ThermoMechanicalElement   element;
      /// Unknowns per point (u_x, u_y, theta, and phi if mixed) and per
      /// cell.
      const unsigned int     n_components;
      const unsigned int     dofs_per_cell;
      dealii::FESystem<2>    fe;
      dealii::Quadrature<2>  quadrature;
      std::unique_ptr<State> state;
      dealii::TimerOutput    computing_timer;

      // The system on the mesh of the present step.
      dealii::types::global_dof_index n_dofs = 0;
      /// Per point: its unknowns by component (invalid: not meshed, or no
      /// such component).
      std::vector<std::array<dealii::types::global_dof_index, 4>> point_dofs;
      std::vector<dealii::types::global_dof_index> cell_dof_indices;
      /// The part of every cell (from its element group).
      std::vector<materials::PartState> cell_parts;
      solid::CellGeometryTable          cell_geometry;
      dealii::AffineConstraints<double> constraints;
      dealii::SparsityPattern           sparsity_pattern;
      dealii::SparseMatrix<double>      system_matrix;
      dealii::Vector<double>            system_rhs;
      solid::SparseLU                   tangent_lu;
      /// Unknowns now and at the step's start (displacement from the mesh
      /// configuration, temperature), the velocity at the start.
      dealii::Vector<double> solution, old_solution, velocity;
      /// At the last assembly: the heat flow out through convection and
      /// radiation, and out through the fixed temperatures (W per mm).
      double surface_loss_rate = 0.0, sink_rate = 0.0;
      /// The largest |F_step - I| of a cell in the last accepted step (its
      /// points' motion in the step, before the remesh).
      double step_deformation = 0.0;
      /// The history at the end of the last step at its quadrature points,
      /// waiting for the transfer.
      transfer::QuadratureStates old_states;

      /// The mesh of the points in state: plate and stream with the
      /// connection zone, or one body; the previous boundary
      /// @p constrained_edges is kept.
      remeshing::Mesh
      generate_mesh(const std::vector<std::array<unsigned int, 2>>
                      &constrained_edges) const;
      void
      create_initial_state();
      void
      setup_system();
      /// The step's starting values from the points.
      void
      initialise_solution();
      /// The conditions at @p time with the part the solution still misses
      /// as inhomogeneity.
      void
      make_constraints();
      /// The condensed Newton system; returns the residual norms of the
      /// momentum and the energy equations.
      std::array<double, 2>
      assemble(const double time, const double dt);
      unsigned int
      solve_step(const double time, const double dt);
      void
      accept_step(const double dt);
      /// What remesh() changed.
      struct RemeshStatistics
      {
        /// Cells not present in the previous mesh.
        unsigned int n_changed_cells = 0;
        unsigned int n_inserted      = 0;
        unsigned int n_removed       = 0;
      };
      /// The mesh of the moved points (with point insertion and removal
      /// first, Algorithm 1, if enabled) and the history transferred to it.
      RemeshStatistics
      remesh();
      /// The bead's free surface: the runs of boundary edges with a stream
      /// point, each as the list of its points in loop order (the body on
      /// the left).
      std::vector<std::vector<unsigned int>>
      bead_outline() const;
      /**
       * The wetting angle at the contact line, through the bead: where the
       * boundary loop passes from the plate surface onto the bead, the
       * wetting_angle() of the bead surface from there over the wetting
       * flank length. -1 without a contact line.
       */
      double
      bead_wetting_angle() const;
      /// The bead outline as CSV (segment, x, y) next to the VTU file.
      void
      write_outline(const std::string &file) const;
      /// dV_0 = J_n^-1 dV_n of quadrature point @p q of @p cell (the
      /// volume in B_0 that the elements integrate over).
      double
      referential_volume(const std::size_t cell, const unsigned int q) const;
      /// The temperature at quadrature point @p q of @p cell, interpolated
      /// from its corners.
      double
      quadrature_temperature(const std::size_t  cell,
                             const unsigned int q) const;
      /// The stress-free volume ratio of quadrature point @p q of @p cell
      /// (materials::PhaseMixture::stress_free_volume()).
      double
      stress_free_volume(const std::size_t cell, const unsigned int q) const;
      /// The internal energy of all elements at the points' temperatures
      /// (mJ per mm of thickness).
      double
      internal_energy() const;
      /// The mass of the plate, stream and connection elements (in the
      /// order of remeshing::ElementGroup): rho_0 of the part times the
      /// referential volume J_n^-1 dV_n of every quadrature point.
      std::array<double, 3>
      group_masses() const;
      /// Per point: the melt fraction at its temperature.
      std::vector<double>
      nodal_melt_fraction() const;
      /// The quadrature points of the cells at the points' placements.
      std::vector<dealii::Point<2>>
      quadrature_points() const;
      const thermal::SurfaceHeatLoss &
      heat_loss_of(const unsigned int a, const unsigned int b) const;
      void
      write_vtu();
      void
      write_restart() const;
      void
      read_restart();
      void
      write_summary(const DepositionSummary &summary) const;
    };
  } // namespace deposition
} // namespace surfin
