#include <surfin/base/input_error.h>
#include <surfin/solid/pfem_solid.h>

#include <sstream>

namespace surfin
{
  namespace solid
  {
    void
    PFEMSolidParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      prm.enter_subsection("discretisation");
      {
        prm.declare_entry("element",
                          "P1P1",
                          Patterns::Selection("TRI3|TRI6|P1P1"),
                          "TRI3: linear triangle; TRI6: quadratic triangle "
                          "(mid-edge nodes regenerated on straight edges after "
                          "each remesh, (4.1) on boundary edges with "
                          "prescribed conditions); P1P1: linear u-phi triangle "
                          "with polynomial pressure projection (4.7).");
        prm.declare_entry("method",
                          "PFEM",
                          Patterns::Selection("PFEM|FEM"),
                          "PFEM: regenerate the mesh from the points after "
                          "every step (updated Lagrangian on B_n); FEM: keep "
                          "the initial mesh (total Lagrangian on B_0).");
        prm.declare_entry(
          "stabilisation factor",
          "K/10",
          Patterns::Anything(),
          "alpha_s^phi of (4.7) in MPa, P1P1 only: a number > 0 or 'K/10' "
          "(the recommendation (4.28)). Giving a number for TRI3/TRI6 is an "
          "error.");
      }
      prm.leave_subsection();

      prm.enter_subsection("material");
      {
        materials::SolidMaterialParameters::declare_parameters(prm);
        prm.declare_entry("density",
                          "1e-3",
                          Patterns::Double(0),
                          "Referential mass density rho_0 (g/mm^3 in the "
                          "g-mm-ms system).");
      }
      prm.leave_subsection();

      prm.enter_subsection("material of body 1");
      {
        prm.declare_entry("own material",
                          "false",
                          Patterns::Bool(),
                          "Whether body 1 of a scene with two bodies (the "
                          "upper block, the cylinder) has the material "
                          "below; otherwise it has that of subsection "
                          "'material'. Density and stabilisation factor are "
                          "those of 'material' and 'discretisation' (K/10 "
                          "takes each body's own K).");
        materials::SolidMaterialParameters::declare_parameters(prm);
      }
      prm.leave_subsection();

      prm.enter_subsection("loads");
      {
        prm.declare_entry("inertia",
                          "false",
                          Patterns::Bool(),
                          "Include the inertia term of (2.13) with implicit "
                          "Euler (2.22); false for quasi-static scenes.");
        prm.declare_entry("body force",
                          "0, 0",
                          Patterns::List(Patterns::Double(), 2, 2),
                          "Body force per unit mass b of (2.4) (mm/ms^2).");
      }
      prm.leave_subsection();

      prm.enter_subsection("time");
      {
        prm.declare_entry("end time",
                          "200",
                          Patterns::Double(),
                          "End of the load ramp and of the run (ms); the load "
                          "factor is t / end time. Must be > 0.");
        prm.declare_entry("output interval",
                          "1",
                          Patterns::Double(),
                          "Output time step dt_out: results, restart files and "
                          "the time-step increase are tied to it. Must be in "
                          "(0, end time].");
        prm.declare_entry("initial time step",
                          "1",
                          Patterns::Double(),
                          "First computation step dt (<= output interval).");
        prm.declare_entry("minimum time step",
                          "1e-6",
                          Patterns::Double(),
                          "The run stops when a failed step would need a "
                          "smaller dt. Must be > 0.");
        prm.declare_entry(
          "growth after easy steps",
          "0",
          Patterns::Integer(0),
          "Double dt (up to the output interval) after this many steps in a "
          "row with fewer than 6 Newton iterations, so that a run recovers "
          "from a phase of small steps between outputs; 0: dt grows only at "
          "output times (with fewer than 6 iterations there).");
        prm.declare_entry("stop after steps",
                          "0",
                          Patterns::Integer(0),
                          "Stop after this many steps of this invocation and "
                          "write a restart file (for batch queues with a wall "
                          "time limit); 0: run to the end time.");
      }
      prm.leave_subsection();

      prm.enter_subsection("nonlinear solver");
      {
        prm.declare_entry("max iterations",
                          "20",
                          Patterns::Integer(1),
                          "Newton iterations before a step counts as failed.");
        prm.declare_entry("relative tolerance",
                          "1e-8",
                          Patterns::Double(0),
                          "Converged when each residual block (forces, and "
                          "the phi constraint of P1P1) is below this times "
                          "its value at the first iteration, or below the "
                          "absolute tolerance, or when the residual stopped "
                          "decreasing at its round-off floor (below 1e-6 "
                          "times its first value, or after a correction "
                          "below 1e-8 times the step's increment).");
        prm.declare_entry("absolute tolerance",
                          "1e-11",
                          Patterns::Double(0),
                          "Absolute residual tolerance (N).");
        prm.declare_entry(
          "predictor",
          "false",
          Patterns::Bool(),
          "Start each step from u_n + dt v_n (the motion of the last step "
          "continued). Saves about one Newton iteration per step on smooth "
          "dead-load paths (moderately constrained block: 3 -> 2), but costs "
          "iterations where the predicted field violates near "
          "incompressibility in a pure displacement element (TRI6 in the "
          "highly constrained block: 3 -> 5).");
        prm.declare_entry(
          "reuse iterations",
          "10",
          Patterns::Integer(0),
          "Solve the Newton systems with GMRES preconditioned by the LU "
          "factors of an earlier tangent, with at most this many iterations; "
          "if that does not reach the reuse tolerance, factorise the current "
          "tangent. The factors are kept over steps while the unknowns keep "
          "their numbering (TRI3 and P1P1 number them by point; no point "
          "inserted or removed) and are refreshed at the first step after "
          "each restart file and after a rollback, so that a resumed run "
          "repeats the uninterrupted one bit for bit. Around the cells that "
          "remeshes created since the factorisation (their points and the "
          "cells touching them) the preconditioner adds an exact solve with "
          "the present tangent; a patch of more than a quarter of the "
          "unknowns is factorised with the whole tangent instead. 0: "
          "factorise in every iteration.");
        prm.declare_entry("reuse tolerance",
                          "1e-10",
                          Patterns::Double(0),
                          "Relative residual of the GMRES solve with reused "
                          "LU factors (small enough to keep Newton's "
                          "quadratic convergence). Once the Newton iteration "
                          "converges quadratically, GMRES stops earlier: at a "
                          "tenth of the residual the next Newton iterate "
                          "will have (C r^2, with the rate C of this step's "
                          "last two iterations, in the first iteration of the "
                          "last step's first two), but not below a tenth of "
                          "the convergence threshold, and never above 1e-3 "
                          "relative.");
        prm.declare_entry("verbose",
                          "false",
                          Patterns::Bool(),
                          "Print the residual norms of every Newton "
                          "iteration (shows the quadratic convergence).");
      }
      prm.leave_subsection();

      prm.enter_subsection("remeshing");
      remeshing::AlphaShapeParameters::declare_parameters(prm);
      prm.declare_entry(
        "region",
        "inside previous boundary",
        Patterns::Selection("inside previous boundary|convex hull"),
        "The triangles of each body's constrained Delaunay triangulation "
        "that the alpha test sees: those inside the body's previous "
        "boundary (its edges are the constraints; a body cannot grow into "
        "the space around it, and where the step pushed two of its sides "
        "into each other the overlap is material), or every triangle of "
        "the convex hull, as in the thesis (4.3, step 4), where only the "
        "alpha test and the boundary refinement keep the body from "
        "filling its concave parts.");
      prm.declare_entry(
        "boundary refinement",
        "true",
        Patterns::Bool(),
        "Remove, after the alpha test, the triangles whose corners all lie "
        "on the previous boundary and that lie outside it by Algorithm 2 "
        "of section 4.3.2 (a corner behind the centroid along its outward "
        "normal, or an outward normal pointing into the triangle). Inside "
        "the previous boundary there are none but at rough corners "
        "(figure 4.19a), where it removes material; with region = convex "
        "hull it removes the triangles across concave parts and gaps.");
      prm.declare_entry(
        "cut-out x range",
        "-inf, inf",
        Patterns::List(Patterns::Anything(), 2, 2),
        "Bounds 'min, max' in x of the region the scene models (inf or "
        "-inf for no bound). A connected part of a body with no point in "
        "the box of this range and the y range has left it, e.g. a chip "
        "that has left a periodic cut-out (which would enter the next "
        "period, not modelled), and is removed with its points.");
      prm.declare_entry("cut-out y range",
                        "-inf, inf",
                        Patterns::List(Patterns::Anything(), 2, 2),
                        "Bounds 'min, max' in y of that region.");
      prm.enter_subsection("material separation");
      remeshing::MaterialSeparationParameters::declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();

      prm.enter_subsection("point adaptivity");
      remeshing::PointAdaptivityParameters::declare_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("transfer");
      transfer::TransferParameters::declare_parameters(prm);
      prm.leave_subsection();

      ContactParameters::declare_parameters(prm);

      RunOutputParameters::declare_parameters(prm);
    }


    const materials::SolidMaterialParameters &
    PFEMSolidParameters::material_of(const unsigned int body) const
    {
      return body == 1 && body_1_own_material ? body_1_material : material;
    }


    double
    PFEMSolidParameters::stabilisation_factor_of(const unsigned int body) const
    {
      return stabilisation_factor > 0.0
               ? stabilisation_factor
               : material_of(body).moduli().bulk_modulus / 10.0;
    }


    void
    PFEMSolidParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "material", [&]() {
        material.parse_parameters(prm);
        density = prm.get_double("density");
      });
      in_subsection(prm, "material of body 1", [&]() {
        body_1_own_material = prm.get_bool("own material");
        body_1_material.parse_parameters(prm);
      });

      in_subsection(prm, "discretisation", [&]() {
        element                   = element_type_from_name(prm.get("element"));
        remesh                    = prm.get("method") == "PFEM";
        stabilisation_factor_text = prm.get("stabilisation factor");
        if (element != ElementType::p1p1)
          require_parameter(stabilisation_factor_text == "K/10",
                            "stabilisation factor",
                            "= " + stabilisation_factor_text +
                              " is given, but only the P1P1 element is "
                              "stabilised (element = " +
                              element_type_name(element) + ")");
        if (stabilisation_factor_text == "K/10")
          stabilisation_factor = 0.0;
        else
          {
            std::istringstream in(stabilisation_factor_text);
            in >> stabilisation_factor;
            require_parameter(!in.fail() && in.eof() &&
                                stabilisation_factor > 0,
                              "stabilisation factor",
                              "= " + stabilisation_factor_text +
                                ": must be a number > 0 or K/10");
          }
      });

      in_subsection(prm, "loads", [&]() {
        inertia           = prm.get_bool("inertia");
        const auto values = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("body force")));
        body_force[0] = values[0];
        body_force[1] = values[1];
      });

      in_subsection(prm, "time", [&]() {
        end_time                = prm.get_double("end time");
        output_interval         = prm.get_double("output interval");
        initial_time_step       = prm.get_double("initial time step");
        minimum_time_step       = prm.get_double("minimum time step");
        stop_after_steps        = prm.get_integer("stop after steps");
        growth_after_easy_steps = prm.get_integer("growth after easy steps");
        require_parameter(end_time > 0, "end time", "must be > 0");
        require_parameter(output_interval > 0 && output_interval <= end_time,
                          "output interval",
                          "must lie in (0, end time]");
        require_parameter(initial_time_step > 0 &&
                            initial_time_step <= output_interval,
                          "initial time step",
                          "must lie in (0, output interval]");
        require_parameter(minimum_time_step > 0 &&
                            minimum_time_step <= initial_time_step,
                          "minimum time step",
                          "must lie in (0, initial time step]");
      });
      require_parameter(!inertia || density > 0,
                        "material/density",
                        "must be > 0 when loads/inertia is true");

      in_subsection(prm, "nonlinear solver", [&]() {
        max_newton_iterations = prm.get_integer("max iterations");
        relative_tolerance    = prm.get_double("relative tolerance");
        absolute_tolerance    = prm.get_double("absolute tolerance");
        verbose_newton        = prm.get_bool("verbose");
        velocity_predictor    = prm.get_bool("predictor");
        gmres_iterations      = prm.get_integer("reuse iterations");
        gmres_tolerance       = prm.get_double("reuse tolerance");
      });

      in_subsection(prm, "remeshing", [&]() {
        alpha_shape.parse_parameters(prm);
        mesh_region         = prm.get("region") == "convex hull"
                                ? remeshing::MeshRegion::convex_hull
                                : remeshing::MeshRegion::inside_constraints;
        boundary_refinement = prm.get_bool("boundary refinement");
        cut_out_x_range     = remeshing::get_range(prm, "cut-out x range");
        cut_out_y_range     = remeshing::get_range(prm, "cut-out y range");
        in_subsection(prm, "material separation", [&]() {
          material_separation.parse_parameters(prm);
        });
      });
      require_parameter(!material_separation.enable || remesh,
                        "remeshing/material separation/enable",
                        "is true, but the material separates only where the "
                        "mesh is regenerated (discretisation/method = PFEM)");

      in_subsection(prm, "point adaptivity", [&]() {
        point_adaptivity.parse_parameters(prm);
      });
      require_parameter(!point_adaptivity.enable || remesh,
                        "point adaptivity/enable",
                        "is true, but points are only inserted and removed "
                        "with discretisation/method = PFEM");

      in_subsection(prm, "transfer", [&]() { transfer.parse_parameters(prm); });

      contact.parse_parameters(prm);
      // FEM with TRI6 is total Lagrangian on the initial mesh, while the
      // contact elements are spanned on the previous placements.
      require_parameter(!contact.enable || element != ElementType::tri6 ||
                          remesh,
                        "contact/enable",
                        "is true, but contact with TRI6 needs "
                        "discretisation/method = PFEM (TRI6 FEM is total "
                        "Lagrangian on the initial mesh)");

      RunOutputParameters::parse_parameters(prm);
    }
  } // namespace solid
} // namespace surfin
