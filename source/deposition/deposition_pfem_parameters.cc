#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_pfem.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace deposition
  {
    void
    DepositionParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.enter_subsection("material");
      {
        materials::PhaseMixtureParameters::declare_parameters(prm);
        prm.declare_entry(
          "transformation heat",
          "true",
          Patterns::Bool(),
          "Whether the heat source of the transformation r_mec (5.37)-(5.38) "
          "(latent heat and the phases' energy difference) enters the energy "
          "balance; the one-element example of figure 5.2 leaves it out.");
      }
      prm.leave_subsection();

      prm.enter_subsection("discretisation");
      {
        prm.declare_entry(
          "element",
          "TRI3",
          Patterns::Selection("TRI3|P1P1"),
          "TRI3: displacement and temperature at the corners (the thesis' "
          "element). P1P1: also a nodal volume ratio phi, relative to the "
          "stress-free volume J_free of the point's part at its temperature, "
          "that sets the volume the law sees (F~ = (phi J_free / J)^(1/3) F, "
          "section 4.1.2 with thermal and transformation stretches), so "
          "that the isochoric flow of the melt does not lock the linear "
          "triangle.");
        prm.declare_entry(
          "stabilisation factor",
          "0.1",
          Patterns::Double(0),
          "alpha_s^phi / K of the projection stabilisation (4.7), P1P1 "
          "only; 0.1 is the recommendation alpha_s^phi = K / 10 of (4.28). "
          "K / G is taken from the melt's Poisson ratio (Table 5.1 gives "
          "both parts the same).");
      }
      prm.leave_subsection();

      prm.enter_subsection("heat loss");
      {
        // Table 5.2: the stream's rough surface under shielding gas loses
        // more than the plate.
        prm.enter_subsection("plate");
        thermal::SurfaceHeatLoss::declare_parameters(prm);
        prm.leave_subsection();
        prm.enter_subsection("stream");
        thermal::SurfaceHeatLoss stream;
        stream.heat_transfer_coefficient = 800e-6;
        stream.emissivity                = 0.81;
        thermal::SurfaceHeatLoss::declare_parameters(prm, stream);
        prm.leave_subsection();
      }
      prm.leave_subsection();

      prm.enter_subsection("loads");
      {
        prm.declare_entry("inertia",
                          "true",
                          Patterns::Bool(),
                          "Include the inertia term of (2.13) with implicit "
                          "Euler (2.22).");
        prm.declare_entry("gravity",
                          "0, -9.81e-3",
                          Patterns::List(Patterns::Double(), 2, 2),
                          "Body force per unit mass b (mm/ms^2).");
      }
      prm.leave_subsection();

      prm.enter_subsection("time");
      {
        prm.declare_entry("end time",
                          "2000",
                          Patterns::Double(),
                          "End of the run (ms). Must be > 0.");
        prm.declare_entry("output interval",
                          "10",
                          Patterns::Double(),
                          "Time between outputs (VTU, restart file); steps "
                          "end on the output times. Must be in (0, end "
                          "time].");
        prm.declare_entry(
          "output interval changes",
          "",
          Patterns::Map(Patterns::Double(0), Patterns::Double(0)),
          "Later output intervals as 'from time: interval, ...' (ms, "
          "increasing times), e.g. '1: 0.5, 50: 10': the deposition stage "
          "needs fine outputs, the hours of cooling coarse ones (and steps "
          "end on output times, so this also caps dt).");
        prm.declare_entry("initial time step",
                          "1e-3",
                          Patterns::Double(),
                          "dt of the first step (ms), in [minimum time step, "
                          "maximum time step].");
        prm.declare_entry("minimum time step",
                          "1e-7",
                          Patterns::Double(),
                          "The run stops when a failed step would need a "
                          "smaller dt (ms).");
        prm.declare_entry("maximum time step",
                          "1",
                          Patterns::Double(),
                          "dt grows up to this (ms).");
        prm.declare_entry("easy iterations",
                          "4",
                          Patterns::Integer(1),
                          "A step that converges in at most this many Newton "
                          "iterations doubles dt for the next one.");
        prm.declare_entry(
          "maximum step deformation",
          "0",
          Patterns::Double(0),
          "The next dt is at most the one at which the largest deformation "
          "of a cell in a step, |F_step - I| of its vertex triangle, reaches "
          "this, extrapolated linearly from the last step (0: no limit). A "
          "cell that inverts in a step fails it (J <= 0); the limit keeps dt "
          "below where that happens, while a rigidly moving body (the "
          "falling stream) does not limit it.");
        prm.declare_entry("stop after steps",
                          "0",
                          Patterns::Integer(0),
                          "Stop after this many steps of this invocation, "
                          "with a restart file (0: run to the end time).");
      }
      prm.leave_subsection();

      prm.enter_subsection("nonlinear solver");
      {
        prm.declare_entry("max iterations",
                          "15",
                          Patterns::Integer(1),
                          "Newton iterations per step before the step is "
                          "retried with half the time step.");
        prm.declare_entry("relative tolerance",
                          "1e-8",
                          Patterns::Double(0),
                          "Converged when the momentum and the energy "
                          "residual have each fallen by this factor from "
                          "the step's first iteration (or below their "
                          "absolute tolerances).");
        prm.declare_entry("force tolerance",
                          "1e-12",
                          Patterns::Double(0),
                          "Absolute tolerance of the momentum residual (N "
                          "per mm of depth in g-mm-ms units).");
        prm.declare_entry("heat tolerance",
                          "1e-12",
                          Patterns::Double(0),
                          "Absolute tolerance of the energy residual (W per "
                          "mm of depth).");
        prm.declare_entry(
          "displacement tolerance",
          "1e-12",
          Patterns::Double(0),
          "Also converged when no displacement of the last correction "
          "exceeds this (mm) and no temperature exceeds the temperature "
          "tolerance: the residual then stands at its round-off floor (the "
          "melt's local viscous iteration and the stiff solid leave one "
          "above the absolute tolerances).");
        prm.declare_entry("temperature tolerance",
                          "1e-9",
                          Patterns::Double(0),
                          "See displacement tolerance (K).");
      }
      prm.leave_subsection();

      prm.enter_subsection("remeshing");
      {
        prm.declare_entry("remesh",
                          "true",
                          Patterns::Bool(),
                          "true: regenerate the mesh from the points after "
                          "every step (PFEM); false: keep the initial "
                          "connectivity (updated-Lagrangian FEM).");
        // The thesis' alpha for the deposition (5.3.3), on the local
        // characteristic length of the mixed plate and stream seeds.
        remeshing::AlphaShapeParameters alpha_shape;
        alpha_shape.alpha       = 1.4;
        alpha_shape.length_mode = remeshing::CharacteristicLength::local;
        remeshing::AlphaShapeParameters::declare_parameters(prm, alpha_shape);
        prm.enter_subsection("connection zone");
        remeshing::ConnectionZoneParameters::declare_parameters(prm);
        prm.leave_subsection();
        prm.enter_subsection("point adaptivity");
        remeshing::PointAdaptivityParameters::declare_parameters(prm);
        prm.leave_subsection();
      }
      prm.leave_subsection();

      prm.enter_subsection("transfer");
      {
        transfer::TransferParameters::declare_parameters(prm);
        prm.declare_entry(
          "elastic reference",
          "true",
          Patterns::Bool(),
          "Re-reference the history of every quadrature point after each "
          "step to its elastic state (F_n = b_e^(1/2), C_v = I, "
          "solid::elastic_reference()): same stress, but what is "
          "transferred stays near the identity in the flowing melt. false "
          "keeps the accumulated F_n and C_v of the thesis, whose separate "
          "interpolation fails in the reference case (doc/ded_deposition.md).");
        prm.declare_entry(
          "carry elastic volume",
          "true",
          Patterns::Bool(),
          "Carry each quadrature point's volume relative to its stress-free "
          "volume (the thermal expansion and transformation stretch at its "
          "temperature, of its part) to the new points of a remesh, so that a "
          "point that lands in a cell of another part or at another "
          "temperature keeps its volumetric stress. false carries det F_n as "
          "it is (the thesis): a new cell of the connection zone on the cold "
          "plate then starts with the volume of the melt, some 7 % more than "
          "that of its solid, and a tension of several GPa "
          "(doc/ded_deposition.md).");
      }
      prm.leave_subsection();

      prm.enter_subsection("results");
      {
        prm.declare_entry("wetting flank length",
                          "0.1",
                          Patterns::Double(0),
                          "Length (mm) of the bead flank from the contact "
                          "line through whose surface points a straight line "
                          "is fitted; its angle with the plate is reported as "
                          "the wetting angle (several seeds, so that neither "
                          "the connection elements at the contact line nor "
                          "one rough point decide it).");
        prm.declare_entry("stopped speed",
                          "1e-3",
                          Patterns::Double(0),
                          "The deposition stage ends when no point moves "
                          "faster than this (mm/ms = m/s).");
        prm.declare_entry("solidified fraction",
                          "1e-4",
                          Patterns::Double(0),
                          "The solidification stage ends when the melt "
                          "fraction is below this everywhere (thesis 5.3.4: "
                          "0.01 %).");
      }
      prm.leave_subsection();

      solid::RunOutputParameters::declare_parameters(prm);
    }


    void
    DepositionParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "material", [&]() {
        element.material.parse_parameters(prm);
        element.transformation_heat = prm.get_bool("transformation heat");
      });
      in_subsection(prm, "discretisation", [&]() {
        element.mixed = prm.get("element") == "P1P1";
        if (element.mixed)
          {
            // K and K / G of the melt: the phi equations weighted by K are
            // forces, and alpha_s^phi / G = factor K / G.
            const double nu = element.material.melt.poisson_ratio;
            const double K =
              element.material.melt.young_modulus / (3.0 * (1.0 - 2.0 * nu));
            element.phi_weight = K;
            element.stabilisation_over_shear =
              prm.get_double("stabilisation factor") * 2.0 * (1.0 + nu) /
              (3.0 * (1.0 - 2.0 * nu));
          }
      });
      const double absolute_zero = element.material.absolute_zero;
      in_subsection(prm, "heat loss/plate", [&]() {
        plate_heat_loss.parse_parameters(prm, absolute_zero);
      });
      in_subsection(prm, "heat loss/stream", [&]() {
        stream_heat_loss.parse_parameters(prm, absolute_zero);
      });
      in_subsection(prm, "loads", [&]() {
        element.inertia = prm.get_bool("inertia");
        const auto g    = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("gravity")));
        element.body_force = dealii::Tensor<1, 2>({g[0], g[1]});
      });
      in_subsection(prm, "time", [&]() {
        end_time               = get_positive_double(prm, "end time");
        output_interval        = get_positive_double(prm, "output interval");
        initial_time_step      = get_positive_double(prm, "initial time step");
        minimum_time_step      = get_positive_double(prm, "minimum time step");
        maximum_time_step      = get_positive_double(prm, "maximum time step");
        easy_newton_iterations = prm.get_integer("easy iterations");
        maximum_step_deformation = prm.get_double("maximum step deformation");
        stop_after_steps         = prm.get_integer("stop after steps");
        require_parameter(output_interval <= end_time,
                          "output interval",
                          "must not exceed the end time");
        output_interval_changes.clear();
        for (const std::string &entry : dealii::Utilities::split_string_list(
               prm.get("output interval changes")))
          {
            const auto pair = dealii::Utilities::split_string_list(entry, ':');
            output_interval_changes.emplace_back(
              dealii::Utilities::string_to_double(pair[0]),
              dealii::Utilities::string_to_double(pair[1]));
            require_parameter(
              output_interval_changes.back().second > 0 &&
                (output_interval_changes.size() == 1 ||
                 output_interval_changes.back().first >
                   output_interval_changes[output_interval_changes.size() - 2]
                     .first),
              "output interval changes",
              "needs intervals > 0 at increasing times");
          }
        require_parameter(minimum_time_step <= initial_time_step &&
                            initial_time_step <= maximum_time_step,
                          "initial time step",
                          "must lie in [minimum time step, maximum time "
                          "step]");
      });
      in_subsection(prm, "nonlinear solver", [&]() {
        max_newton_iterations  = prm.get_integer("max iterations");
        relative_tolerance     = prm.get_double("relative tolerance");
        force_tolerance        = prm.get_double("force tolerance");
        heat_tolerance         = prm.get_double("heat tolerance");
        displacement_tolerance = prm.get_double("displacement tolerance");
        temperature_tolerance  = prm.get_double("temperature tolerance");
      });
      in_subsection(prm, "remeshing", [&]() {
        remesh = prm.get_bool("remesh");
        alpha_shape.parse_parameters(prm);
        in_subsection(prm, "connection zone", [&]() {
          connection.parse_parameters(prm);
        });
        in_subsection(prm, "point adaptivity", [&]() {
          point_adaptivity.parse_parameters(prm);
        });
        require_parameter(!point_adaptivity.enable || remesh,
                          "point adaptivity/enable",
                          "is true, but points are only inserted and removed "
                          "with remesh = true");
      });
      in_subsection(prm, "transfer", [&]() {
        transfer.parse_parameters(prm);
        elastic_reference    = prm.get_bool("elastic reference");
        carry_elastic_volume = prm.get_bool("carry elastic volume");
      });
      in_subsection(prm, "results", [&]() {
        wetting_flank       = get_positive_double(prm, "wetting flank length");
        stopped_speed       = get_positive_double(prm, "stopped speed");
        solidified_fraction = get_positive_double(prm, "solidified fraction");
      });
      solid::RunOutputParameters::parse_parameters(prm);
    }

    double
    DepositionParameters::output_interval_at(const double time) const
    {
      double interval = output_interval;
      for (const auto &[from, later_interval] : output_interval_changes)
        if (time >= from)
          interval = later_interval;
      return interval;
    }


    unsigned int
    DepositionParameters::steps_to_end(const double time,
                                       const double time_step,
                                       const double next_output_time) const
    {
      unsigned int n = 0;
      double       t = time, dt = time_step, output = next_output_time;
      const double eps = 1e-12 * end_time;
      while (t < end_time - eps)
        {
          const double target = std::min(t + dt, output);
          if (std::abs(target - output) <= eps)
            output = std::min(output + output_interval_at(target), end_time);
          t  = target;
          dt = std::min(2.0 * dt, maximum_time_step);
          ++n;
        }
      return n;
    }
  } // namespace deposition
} // namespace surfin
