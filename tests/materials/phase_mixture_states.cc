// The melt/solid phase-mixture law (Algorithm 3) against states whose
// answer is known without it:
// - stress-free states: the plate at its initial temperature, after free
//   thermal expansion, and molten with its transformation stretch; the
//   stream solidified and cooled to 25 C with its transformation stretch
//   (5.15) and thermal contraction (5.17); the stress-free volume that the
//   law reports for them, and for half-molten points, where it is the
//   mixture's (its pressure vanishes there);
// - under a large held shear the melt's flow keeps det C_v = 1 and relaxes
//   the stress completely, also in one step of 1000 tau (tau = 2 eta_v /
//   G_mel; the small-strain Maxwell responses are in maxwell_melt.cc);
// - the heat released by cooling through the melt range against the
//   enthalpy jump rho_0 [L + (c_mel - c_sol) theta_abs] integrated over
//   zeta_mel (independent quadrature), for both discretisations of the
//   melt rate, in small steps and in one step across the range, and the
//   difference quotient's steps against the change of the internal energy
//   (exact: the discrete energy balance is conserved);
// - E_sol(1350 C) = 86.7 GPa, the value the thesis states below (5.51);
// - bad coefficients give an InputError naming the parameter.
#include <deal.II/base/parameter_handler.h>

#include <surfin/base/input_error.h>
#include <surfin/materials/phase_mixture.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

using namespace dealii;
using namespace surfin::materials;

namespace
{
  Tensor<2, 3>
  isotropic(const double J)
  {
    Tensor<2, 3> F;
    for (unsigned int i = 0; i < 3; ++i)
      F[i][i] = std::cbrt(J);
    return F;
  }

  void
  stress_free_states(const PhaseMixture &law,
                     const PartState    &plate,
                     const PartState    &stream)
  {
    const auto  &p     = law.parameters();
    const auto   I     = unit_symmetric_tensor<3>();
    const double J_tra = p.transformation_stretch;
    struct Case
    {
      const char  *name;
      Tensor<2, 3> F;
      double       theta;
      PartState    part;
    };
    const Case cases[] = {
      {"plate at its initial temperature", isotropic(1.0), 25.0, plate},
      {"plate expanded freely at 1000 C",
       isotropic(std::exp(p.solid.thermal_expansion * (1000.0 - 25.0))),
       1000.0,
       plate},
      {"plate molten at 1800 C, expanded by J_tra = 1.058",
       isotropic(J_tra),
       1800.0,
       plate},
      {"stream solidified and cooled to 25 C",
       isotropic(1.0 / J_tra *
                 std::exp(p.solid.thermal_expansion *
                          (25.0 - (p.melt_temperature - p.melt_range)))),
       25.0,
       stream}};
    for (const auto &c : cases)
      {
        const auto r = law.evaluate(c.F, c.theta, c.theta, I, 1.0, c.part);
        std::cout << c.name << ": |P| / E_mel below 1e-9: "
                  << (r.piola_stress.norm() / p.melt.young_modulus < 1e-9
                        ? "yes"
                        : "NO")
                  << ", stress_free_volume = det F to 1e-12: "
                  << (std::abs(law.stress_free_volume(c.theta, c.part).ratio -
                               determinant(c.F)) < 1e-12
                        ? "yes"
                        : "NO")
                  << std::endl;
      }

    // Half molten, the phases' stress-free volumes differ by J_tra; the
    // mixture carries no stress at the volume the law reports, and does at
    // the phases' own volumes.
    const std::pair<const char *, PartState> parts[] = {{"plate", plate},
                                                        {"stream", stream}};
    for (const auto &[name, part] : parts)
      {
        const double theta  = p.melt_temperature;
        const double J_free = law.stress_free_volume(theta, part).ratio;
        const auto   r =
          law.evaluate(isotropic(J_free), theta, theta, I, 1.0, part);
        const auto r_1 =
          law.evaluate(isotropic(1.0), theta, theta, I, 1.0, part);
        std::ostringstream line;
        line << name << " half molten: J_free = " << std::setprecision(6)
             << J_free << ", |P| / E_mel below 1e-9 there: "
             << (r.piola_stress.norm() / p.melt.young_modulus < 1e-9 ? "yes"
                                                                     : "NO")
             << ", |P| at J = 1: " << std::setprecision(3)
             << r_1.piola_stress.norm() << " MPa";
        std::cout << line.str() << std::endl;
      }
  }

  void
  maxwell_flow(const PhaseMixture &law, const PartState &stream)
  {
    const auto  &p = law.parameters();
    const double G = p.melt.young_modulus / (2.0 + 2.0 * p.melt.poisson_ratio);
    const double tau   = 2.0 * p.melt.viscosity / G;
    const double theta = 1800.0;

    // Large shear: the flow relaxes it completely and keeps det C_v = 1;
    // a single step of 1000 tau converges as well.
    for (const double steps_per_tau : {10.0, 1e-3})
      {
        Tensor<2, 3> F            = isotropic(1.0);
        F[0][1]                   = 1.0;
        SymmetricTensor<2, 3> C_v = unit_symmetric_tensor<3>();
        const double          dt  = tau / steps_per_tau;
        const unsigned int    n =
          std::max(1u, static_cast<unsigned int>(20.0 * steps_per_tau));
        double det_error = 0.0, stress = 0.0;
        for (unsigned int step = 0; step < n; ++step)
          {
            const auto r = law.evaluate(F, theta, theta, C_v, dt, stream);
            C_v          = r.viscous_deformation;
            det_error = std::max(det_error, std::abs(determinant(C_v) - 1.0));
            stress    = r.piola_stress.norm();
          }
        std::cout << "Maxwell flow, gamma = 1, " << n
                  << (n == 1 ? " step" : " steps") << " of " << dt / tau
                  << " tau: det C_v - 1 below 1e-12: "
                  << (det_error < 1e-12 ? "yes" : "NO");
        // One implicit Euler step leaves about 1 / (1 + dt / tau) of it.
        const double expected = n == 1 ? 2.0 / (1.0 + dt / tau) : 1e-6;
        std::cout << ", |P| / G below " << expected << ": "
                  << (stress / G < expected ? "yes" : "NO") << std::endl;
      }
  }

  void
  latent_heat(PhaseMixtureParameters parameters, const PartState &stream)
  {
    // Mechanics switched off (vanishing moduli, no expansion), so that the
    // heat released is the caloric part alone.
    parameters.melt.young_modulus        = 1e-9;
    parameters.solid.young_modulus       = 1e-9;
    parameters.solid.young_modulus_slope = 0.0;
    parameters.solid.thermal_expansion   = 0.0;
    const auto  &p                       = parameters;
    const double rho_0                   = p.melt.density;
    const double theta_0 = 1600.0, theta_1 = 1200.0;

    // Reference: rho_0 int [L + (c_mel - c_sol) theta_abs] (-dzeta), by
    // composite Simpson in theta.
    const unsigned int m         = 20000;
    double             reference = 0.0;
    for (unsigned int k = 0; k <= m; ++k)
      {
        const double theta = theta_1 + (theta_0 - theta_1) * k / m;
        const double t =
          std::tanh(2.0 / p.melt_range * (theta - p.melt_temperature));
        const double dzeta = (1.0 - t * t) / p.melt_range;
        const double f =
          (p.solid.specific_latent_heat +
           (p.melt.specific_heat_capacity - p.solid.specific_heat_capacity) *
             (theta - p.absolute_zero)) *
          dzeta;
        reference += f * (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0));
      }
    reference *= rho_0 * (theta_0 - theta_1) / (3.0 * m);

    std::cout << "heat released cooling the melt from 1600 to 1200 C, "
                 "rho_0 int [L + (c_mel - c_sol) theta_abs] dzeta = "
              << std::setprecision(5) << reference << " mJ/mm^3:" << std::endl;
    for (const auto rate :
         {PhaseMixtureParameters::TransformationRate::difference_quotient,
          PhaseMixtureParameters::TransformationRate::tangent})
      {
        parameters.transformation_rate = rate;
        const PhaseMixture law_of_rate(parameters);
        for (const unsigned int n : {400u, 1u})
          {
            double       released = 0.0, energy_change = 0.0;
            const double dt = 1.0;
            for (unsigned int step = 0; step < n; ++step)
              {
                const double theta_old =
                  theta_0 + (theta_1 - theta_0) * step / n;
                const double theta =
                  theta_0 + (theta_1 - theta_0) * (step + 1) / n;
                const auto r = law_of_rate.evaluate(isotropic(1.0),
                                                    theta,
                                                    theta_old,
                                                    unit_symmetric_tensor<3>(),
                                                    dt,
                                                    stream);
                released += r.thermal.heat_source * dt;
                energy_change += r.thermal.heat_capacity * (theta - theta_old) -
                                 r.thermal.heat_source * dt;
              }
            std::cout
              << "  "
              << (rate == PhaseMixtureParameters::TransformationRate::tangent
                    ? "tangent rate (Algorithm 3)"
                    : "difference quotient")
              << ", " << n << (n == 1 ? " step: " : " steps: ") << std::fixed
              << std::setprecision(4) << released / reference
              << std::defaultfloat << " of it";
            if (n > 1)
              std::cout << " (within 1e-3: "
                        << (std::abs(released / reference - 1.0) < 1e-3 ? "yes"
                                                                        : "NO")
                        << ")";
            std::cout << std::endl;
            // The difference quotient conserves energy: the steps' c_0
            // (theta - theta_n) - r dt add up to the change of the
            // internal energy, however the path splits it into sensible
            // and latent heat.
            if (rate ==
                PhaseMixtureParameters::TransformationRate::difference_quotient)
              {
                const double exact =
                  law_of_rate.internal_energy(theta_1, stream) -
                  law_of_rate.internal_energy(theta_0, stream);
                std::cout << "    c_0 (theta - theta_n) - r dt summed = the "
                             "internal energy change to 1e-12: "
                          << (std::abs(energy_change - exact) <
                                  1e-12 * std::abs(exact)
                                ? "yes"
                                : "NO")
                          << std::endl;
              }
          }
      }
  }

  void
  bad_input()
  {
    for (const auto &[path, value] :
         {std::pair<std::string, std::string>{"melt range", "0"},
          {"melt/viscosity", "-1"},
          {"solid/Poisson ratio", "0.5"}})
      {
        ParameterHandler prm;
        PhaseMixtureParameters::declare_parameters(prm);
        const auto slash = path.find('/');
        if (slash != std::string::npos)
          {
            prm.enter_subsection(path.substr(0, slash));
            prm.set(path.substr(slash + 1), value);
            prm.leave_subsection();
          }
        else
          prm.set(path, value);
        PhaseMixtureParameters parameters;
        try
          {
            parameters.parse_parameters(prm);
            std::cout << path << " = " << value << ": accepted (wrong)"
                      << std::endl;
          }
        catch (const surfin::InputError &error)
          {
            std::cout << path << " = " << value << ": " << error.what()
                      << std::endl;
          }
      }
  }
} // namespace

int
main()
{
  PhaseMixtureParameters parameters;
  const PhaseMixture     law(parameters);
  PartState              plate, stream;
  plate.initial_phase        = PartState::InitialPhase::solid;
  plate.initial_temperature  = 25.0;
  stream.initial_phase       = PartState::InitialPhase::melt;
  stream.initial_temperature = 1738.0;

  stress_free_states(law, plate, stream);
  maxwell_flow(law, stream);
  latent_heat(parameters, stream);
  std::cout << "E_sol(1350 C) = " << std::setprecision(4)
            << law.solid_young_modulus(1350.0) / 1e3
            << " GPa (thesis: 86.7 GPa)" << std::endl;
  bad_input();
}
