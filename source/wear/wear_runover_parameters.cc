#include <surfin/base/input_error.h>
#include <surfin/wear/wear_runover.h>

#include <cmath>

namespace surfin
{
  namespace wear
  {
    void
    WearRunoverParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("dimension",
                        "2",
                        dealii::Patterns::Integer(2, 3),
                        "2: plane strain, for z-invariant surfaces (0 deg "
                        "sinusoid, flat tool); 3: the full cut-out.");
      prm.enter_subsection("tool");
      ToolSurfaceParameters::declare_parameters(prm);
      ToolModelParameters::declare_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("sheet");
      prm.declare_entry("element size",
                        "0.01",
                        dealii::Patterns::Double(),
                        "l_e in mm (3.4.1): the sheet's elements measure "
                        "'contact element factor' l_e at the contact surface "
                        "and grow to 'top element factor' l_e at the top.");
      prm.declare_entry("contact element factor",
                        "0.8",
                        dealii::Patterns::Double(),
                        "Element size at the contact surface over l_e.");
      prm.declare_entry("top element factor",
                        "3",
                        dealii::Patterns::Double(),
                        "Largest element size (towards the top) over l_e.");
      prm.declare_entry("height factor",
                        "0.75",
                        dealii::Patterns::Double(),
                        "Height of the sheet cut-out over lambda (3.2).");
      prm.declare_entry(
        "rezoning strain",
        "0.5",
        dealii::Patterns::Double(0.0),
        "Rezone the sheet during the drag when the largest |F - I| "
        "(Frobenius norm of the deformation gradient since the sheet was "
        "last meshed, at a quadrature point) exceeds this; 0: never (a "
        "purely Lagrangian sheet). The crests shear the sheet's surface "
        "layer by several hundred per cent over a passover, which distorts "
        "a Lagrangian mesh into slivers (mu_x then depends on l_e by 6 %, "
        "and the drag fails at l_e = 7 um). A rezone puts the initial "
        "structured mesh, moved with the top, on the current configuration "
        "(between the current bottom surface and the top), interpolates "
        "the state (V_e^-1 and eps_p) linearly from the quadrature points "
        "of the old cell that holds each new one, and takes the contact "
        "history of the nearest old contact point. Only J2 plasticity "
        "sheets are rezoned (a Neo-Hooke sheet stays elastic, and its law "
        "has no intermediate configuration to carry the strain).");
      prm.enter_subsection("material");
      materials::SolidMaterialParameters::declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();

      prm.enter_subsection("contact");
      materials::FrictionLaw::declare_parameters(prm);
      prm.declare_entry("penalty factor",
                        "10",
                        dealii::Patterns::Double(),
                        "Normal and tangential penalty eps = factor E / l_e "
                        "(E the sheet's Young's modulus). The augmented "
                        "Lagrangian removes the normal penetration it leaves; "
                        "the tangential penalty is the elastic stick slip.");
      prm.declare_entry("penetration tolerance",
                        "1e-3",
                        dealii::Patterns::Double(),
                        "Uzawa iterations of the pressure multipliers stop "
                        "when no contact point penetrates more than this "
                        "times l_e.");
      prm.declare_entry("max Uzawa iterations",
                        "10",
                        dealii::Patterns::Integer(1),
                        "Most augmented-Lagrangian updates per increment.");
      prm.declare_entry("points per face direction",
                        "3",
                        dealii::Patterns::Integer(1, 6),
                        "Gauss points per direction of a sheet contact face "
                        "(the contact points).");
      prm.leave_subsection();

      prm.enter_subsection("load");
      prm.declare_entry("contact pressure",
                        "250",
                        dealii::Patterns::Double(),
                        "|t_ext| in MPa: F_ext = lambda lambda_lat t_ext "
                        "presses the sheet on the tool.");
      prm.declare_entry("closing displacement",
                        "2e-4",
                        dealii::Patterns::Double(),
                        "Downward displacement of the top (mm) that closes "
                        "the contact before F_ext is applied (step 1 of 3.3).");
      prm.declare_entry("load increments",
                        "4",
                        dealii::Patterns::Integer(1),
                        "Increments of step 2 (apply F_ext).");
      prm.declare_entry("drag velocity",
                        "0.01",
                        dealii::Patterns::Double(),
                        "|u_d dot| in mm/s (time = drag distance / velocity; "
                        "the model is rate independent).");
      prm.declare_entry("top in z",
                        "free",
                        dealii::Patterns::Selection("free|fixed"),
                        "3d: the lateral displacement u_z of the top. free: "
                        "the sheet may slide laterally; equilibrium then makes "
                        "the net lateral contact force vanish, so that mu_z = "
                        "0 and alpha_res = 0 for any structure. fixed: u_z = "
                        "0 on the top, whose lateral reaction gives mu_z (the "
                        "contact surface still slides laterally as the sheet "
                        "shears).");
      prm.declare_entry("drag periods",
                        "2",
                        dealii::Patterns::Double(),
                        "Drag distance over lambda (the sheet crosses the "
                        "middle period of the 3 lambda tool completely).");
      prm.declare_entry("drag increment",
                        "0.25",
                        dealii::Patterns::Double(),
                        "Drag per increment over l_e (halved where Newton "
                        "fails). On the 0 deg sinusoid at l_e = 10 um, 0.25 "
                        "takes fewer Newton iterations in all than 0.5, "
                        "which fails and is cut back in every third "
                        "increment.");
      prm.declare_entry("average from",
                        "1",
                        dealii::Patterns::Double(),
                        "Start of the averaging window of (3.18), as drag "
                        "distance over lambda. After one period of drag the "
                        "sheet has left its initial stick and plastic "
                        "build-up; the window [1, 2] is then one whole period "
                        "of the structure under steady sliding.");
      prm.declare_entry("average to",
                        "2",
                        dealii::Patterns::Double(),
                        "End of the averaging window (drag over lambda).");
      prm.leave_subsection();

      prm.enter_subsection("wear");
      prm.declare_entry("law",
                        "dissipation",
                        dealii::Patterns::Selection("dissipation|pressure"),
                        "Archard law on the tool (3.10): dissipation-based "
                        "K t_T . s or pressure-based K~ p |s| with K~ = mu K.");
      prm.declare_entry("coefficient",
                        "1e-9",
                        dealii::Patterns::Double(),
                        "Referential wear coefficient K of the tool in "
                        "mm^2/N (the sheet does not wear).");
      prm.declare_entry("maximum depth ratio",
                        "0.02",
                        dealii::Patterns::Double(),
                        "delta_max of (3.34): the upscaling M keeps M max "
                        "V_W <= delta_max l_e.");
      prm.declare_entry("max cycles per passover",
                        "0",
                        dealii::Patterns::Double(0.0),
                        "An upper bound of the upscaling M besides "
                        "delta_max (0: none). Where a cycle wears so little "
                        "that delta_max would let one passover stand for the "
                        "whole target (the scarab scene: 1e-5 mm in 10k "
                        "cycles), this sets how often the friction of the "
                        "wearing tool is measured.");
      prm.declare_entry(
        "tool wear",
        "swept",
        dealii::Patterns::Selection("swept|periodic"),
        "What a passover's wear does to the tool's 3 lambda. swept (the "
        "thesis): every tool point keeps the wear the sheet left on it; only "
        "the middle period is passed over by the whole sheet cut-out, so the "
        "tool wears as a trapezoid and is no longer lambda-periodic while the "
        "sheet is, which opens contact at the periodic boundary as the wear "
        "grows. periodic: the middle period's wear is applied to all three "
        "periods, so the tool stays periodic, as a long tool under a long "
        "sheet does; the tool's worn volume is then three times the middle "
        "period's, not the sum of the contact contributions.");
      prm.declare_entry("target cycles",
                        "300000",
                        dealii::Patterns::Double(),
                        "Passovers repeat until the cycles (sum of M) reach "
                        "this.");
      prm.declare_entry("max passovers",
                        "1000",
                        dealii::Patterns::Integer(1),
                        "Stop after this many passovers even if the target "
                        "is not reached.");
      prm.declare_entry("grid spacing factor",
                        "0.5",
                        dealii::Patterns::Double(),
                        "Spacing of the tool's wear grid over l_e. In 3d a "
                        "grid finer than the sheet's contact faces (contact "
                        "element factor) deposits even a uniform wear in "
                        "stripes along the sliding. The honeycomb's h_0 is "
                        "sampled apart from this grid (tool/honeycomb/"
                        "sampling spacing).");
      prm.leave_subsection();

      prm.enter_subsection("solver");
      prm.declare_entry("max Newton iterations",
                        "25",
                        dealii::Patterns::Integer(1),
                        "Newton iterations per Uzawa iteration before the "
                        "increment is cut back.");
      prm.declare_entry("force tolerance",
                        "1e-10",
                        dealii::Patterns::Double(),
                        "Newton converges when the residual's Euclidean norm "
                        "is below this times F_ext.");
      prm.declare_entry("max cutbacks",
                        "6",
                        dealii::Patterns::Integer(0),
                        "Halvings of an increment before the passover "
                        "stops.");
      prm.declare_entry(
        "linear solver",
        "automatic",
        dealii::Patterns::Selection(
          "automatic|KLU|UMFPACK|GMRES with reused UMFPACK|GMRES with AMG"),
        "Solver of the Newton tangent. KLU reuses the pivots of the "
        "passover's first factorisation while their growth stays within a "
        "factor of 100: for the 2d cut-out (500-900 unknowns) it takes half to "
        "three quarters of UMFPACK's time. UMFPACK (METIS ordering) "
        "factorises afresh at every Newton iteration; its supernodal kernels "
        "suit the fill-in of the 3d cut-out (2k-50k unknowns), where KLU is "
        "several times slower. 'GMRES with reused UMFPACK' preconditions "
        "GMRES with the UMFPACK factors of an earlier tangent and "
        "refactorises only when GMRES needs more than 'GMRES iterations'. "
        "'GMRES with AMG' preconditions GMRES with Trilinos ML's algebraic "
        "multigrid (smoothed aggregation, the translations as near null "
        "space), its hierarchy rebuilt on the same terms; at l_e = 10 um in 3d "
        "it solves in about half the time of the reused factors "
        "(doc/benchmarks/wear_runover_linear_solver.md). automatic: KLU in "
        "2d; in 3d GMRES with reused UMFPACK below 10000 unknowns (at 5376 "
        "both GMRES methods take the same time, at 1800 AMG is 1.5 times "
        "slower), GMRES with AMG above; on several MPI processes GMRES with "
        "AMG always (the only method for the distributed tangent).");
      prm.declare_entry("GMRES iterations",
                        "0",
                        dealii::Patterns::Integer(0),
                        "Iterations GMRES may take with reused factors or a "
                        "reused multigrid hierarchy before the tangent is "
                        "factorised or the hierarchy rebuilt (a fresh "
                        "hierarchy may take ten times as many). 0: 20 with "
                        "reused UMFPACK, 100 with AMG.");
      prm.declare_entry("GMRES tolerance",
                        "1e-8",
                        dealii::Patterns::Double(),
                        "GMRES stops at this times the Newton residual, or "
                        "earlier once Newton converges quadratically: at a "
                        "tenth of the residual the next iterate will have "
                        "(never looser than 1e-3 times the Newton residual).");
      prm.leave_subsection();

      prm.enter_subsection("output");
      prm.declare_entry("directory",
                        "output/wear_runover",
                        dealii::Patterns::Anything(),
                        "Folder of all output (created if missing).");
      prm.declare_entry("sheet vtu every",
                        "0",
                        dealii::Patterns::Integer(0),
                        "Write the sheet (displacement, von Mises, plastic "
                        "strain) every this many drag increments of each "
                        "passover, and at its end; 0: never.");
      prm.declare_entry("print timing",
                        "true",
                        dealii::Patterns::Bool(),
                        "Print the ETA in the progress lines and the timing "
                        "summary at the end (off in tests, where output must "
                        "be deterministic).");
      prm.leave_subsection();

      prm.enter_subsection("restart");
      prm.declare_entry("resume",
                        "false",
                        dealii::Patterns::Bool(),
                        "Continue from restart.bin of the output folder "
                        "(written after every passover).");
      prm.declare_entry("stop after passovers",
                        "0",
                        dealii::Patterns::Integer(0),
                        "Stop after this many passovers of this run (0: "
                        "never), e.g. to test a restart.");
      prm.leave_subsection();
    }


    void
    WearRunoverParameters::parse_parameters(dealii::ParameterHandler &prm,
                                            const int                 dim)
    {
      in_subsection(prm, "tool", [&]() {
        tool.parse_parameters(prm, dim);
        tool_model.parse_parameters(prm);
      });
      in_subsection(prm, "sheet", [&]() {
        element_size = get_positive_double(prm, "element size");
        contact_element_factor =
          get_positive_double(prm, "contact element factor");
        top_element_factor = get_positive_double(prm, "top element factor");
        height_factor      = get_positive_double(prm, "height factor");
        in_subsection(prm, "material", [&]() {
          material.parse_parameters(prm);
        });
        const double lambda = tool.period_x();
        rezoning_strain     = prm.get_double("rezoning strain");
        // A sheet without plastic history stays elastic and does not
        // distort; its law has no intermediate configuration to carry a
        // rezone.
        if (!material.law->has_history())
          rezoning_strain = 0.0;
        require_parameter(
          lambda / (contact_element_factor * element_size) >= 4.0 - 1e-12,
          "element size",
          "gives fewer than 4 elements per wavelength (lambda "
          "= " +
            std::to_string(lambda) +
            " mm, contact "
            "elements of " +
            std::to_string(contact_element_factor * element_size) + " mm)");
      });
      // k_f from the initial yield stress of the sheet's hardening law
      // (Swift: K_s eps_0^n).
      const double yield_stress =
        std::isfinite(material.law->initial_yield_stress())
          ? material.law->initial_yield_stress()
          : 0.0;
      in_subsection(prm, "contact", [&]() {
        friction.parse_parameters(prm, yield_stress);
        require_parameter(friction.type ==
                              materials::FrictionLaw::Type::coulomb ||
                            yield_stress > 0.0,
                          "law",
                          "needs k_f from a J2 plasticity sheet material");
        penalty_factor = get_positive_double(prm, "penalty factor");
        penetration_tolerance =
          get_positive_double(prm, "penetration tolerance");
        max_uzawa_iterations = prm.get_integer("max Uzawa iterations");
        contact_points       = prm.get_integer("points per face direction");
      });
      in_subsection(prm, "load", [&]() {
        contact_pressure = prm.get_double("contact pressure");
        require_parameter(contact_pressure > 0.0,
                          "contact pressure",
                          "must be > 0: a pressure of " +
                            prm.get("contact pressure") +
                            " MPa never closes the contact");
        closing_displacement = prm.get_double("closing displacement");
        require_parameter(closing_displacement > 0.0,
                          "closing displacement",
                          "must be > 0 (downwards), or the contact never "
                          "closes (is " +
                            prm.get("closing displacement") + ")");
        load_increments = prm.get_integer("load increments");
        drag_velocity   = get_positive_double(prm, "drag velocity");
        drag_periods    = get_positive_double(prm, "drag periods");
        top_fixed_in_z  = prm.get("top in z") == "fixed";
        drag_increment  = get_positive_double(prm, "drag increment");
        average_from    = prm.get_double("average from");
        average_to      = prm.get_double("average to");
        require_parameter(average_from >= 0.0 && average_from < average_to &&
                            average_to <= drag_periods + 1e-12,
                          "average to",
                          "the window [average from, average to] must lie "
                          "in [0, drag periods] and be non-empty");
      });
      in_subsection(prm, "wear", [&]() {
        archard_law = prm.get("law") == "dissipation" ? ArchardLaw::dissipation
                                                      : ArchardLaw::pressure;
        wear_coefficient = prm.get_double("coefficient");
        require_parameter(wear_coefficient >= 0.0,
                          "coefficient",
                          "must not be negative (is " + prm.get("coefficient") +
                            " mm^2/N)");
        maximum_depth_ratio = prm.get_double("maximum depth ratio");
        require_parameter(maximum_depth_ratio > 0.0 &&
                            maximum_depth_ratio <= 1.0,
                          "maximum depth ratio",
                          "delta_max must lie in (0, 1] (is " +
                            prm.get("maximum depth ratio") + ")");
        target_cycles = prm.get_double("target cycles");
        require_parameter(target_cycles >= 1.0,
                          "target cycles",
                          "must be at least 1 (is " + prm.get("target cycles") +
                            ")");
        max_cycles_per_passover = prm.get_double("max cycles per passover");
        max_passovers           = prm.get_integer("max passovers");
        periodic_tool_wear      = prm.get("tool wear") == "periodic";
        grid_spacing_factor = get_positive_double(prm, "grid spacing factor");
        require_parameter(archard_law == ArchardLaw::dissipation ||
                            friction.type ==
                              materials::FrictionLaw::Type::coulomb ||
                            friction.type ==
                              materials::FrictionLaw::Type::combined,
                          "law",
                          "pressure needs a Coulomb coefficient mu for K~ = "
                          "mu K");
      });
      in_subsection(prm, "solver", [&]() {
        max_newton_iterations    = prm.get_integer("max Newton iterations");
        force_tolerance          = get_positive_double(prm, "force tolerance");
        max_cutbacks             = prm.get_integer("max cutbacks");
        const std::string solver = prm.get("linear solver");
        using Method             = solid::TangentSolver::Method;
        linear_solver.reset();
        if (solver == "KLU")
          linear_solver = Method::klu;
        else if (solver == "UMFPACK")
          linear_solver = Method::umfpack;
        else if (solver == "GMRES with reused UMFPACK")
          linear_solver = Method::gmres_with_reused_umfpack;
        else if (solver == "GMRES with AMG")
          linear_solver = Method::gmres_with_amg;
        gmres_iterations = prm.get_integer("GMRES iterations");
        gmres_tolerance  = get_positive_double(prm, "GMRES tolerance");
        require_parameter(gmres_tolerance < 1.0,
                          "GMRES tolerance",
                          "must be < 1 (is " + prm.get("GMRES tolerance") +
                            ")");
      });
      in_subsection(prm, "output", [&]() {
        output_directory = prm.get("directory");
        sheet_vtu_every  = prm.get_integer("sheet vtu every");
        print_timing     = prm.get_bool("print timing");
      });
      in_subsection(prm, "restart", [&]() {
        resume               = prm.get_bool("resume");
        stop_after_passovers = prm.get_integer("stop after passovers");
      });
    }
  } // namespace wear
} // namespace surfin
