// The melt of the phase-mixture law (Algorithm 3, lines 16-22) as a Maxwell
// fluid, against the linear Maxwell model with the relaxation time
// lambda = 2 eta_v / G_mel (the rate factor of (5.26) with M_v of (5.27) is
// G_mel / (2 eta_v)) and the shear viscosity eta = G_mel lambda = 2 eta_v:
// - stress relaxation after a held shear gamma_0 = 1e-4:
//   sigma_xy = G gamma_0 exp(-t / lambda);
// - start-up of simple shear at gamma_dot lambda = 1e-4:
//   sigma_xy = eta gamma_dot (1 - exp(-t / lambda)).
// Both within 1e-3 of their scale (G gamma_0, eta gamma_dot) at every step
// up to t = 5 lambda, with 500 implicit Euler steps per lambda (the time
// discretisation error is at most exp(-1) / 1000 = 3.7e-4 of the scale).
// Then the start-up at Weissenberg numbers Wi = gamma_dot lambda = 0.1, 1,
// 3, 10 against the upper-convected Maxwell model (UCM), whose shear stress
// is the linear one at every Wi and whose first normal stress difference is
// N1 = 2 eta lambda gamma_dot^2 [1 - (1 + t / lambda) exp(-t / lambda)]: the
// table of the departure (doc/ded_deposition.md, chart by
// contrib/plotting/plot_maxwell.py).
#include <surfin/materials/phase_mixture.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <stdexcept>

using namespace dealii;
using namespace surfin::materials;

namespace
{
  /// Cauchy stress sigma = P F^T / J.
  Tensor<2, 3>
  cauchy_stress(const Tensor<2, 3> &P, const Tensor<2, 3> &F)
  {
    return P * transpose(F) / determinant(F);
  }

  struct Shear
  {
    const PhaseMixture &law;
    PartState           melt;
    double              theta = 1800.0; // fully molten (zeta = 1 - 1e-14)
    double              G, lambda;

    explicit Shear(const PhaseMixture &law)
        : law(law)
    {
      const auto &p            = law.parameters();
      melt.initial_phase       = PartState::InitialPhase::melt;
      melt.initial_temperature = 1738.0;
      G      = p.melt.young_modulus / (2.0 + 2.0 * p.melt.poisson_ratio);
      lambda = 2.0 * p.melt.viscosity / G;
    }

    /// Runs the shear gamma(t) in @p steps_per_lambda steps per lambda up to
    /// @p end (in lambda); calls @p visit(t / lambda, sigma) after each step.
    template <typename Gamma, typename Visit>
    void
    run(const Gamma       &gamma,
        const unsigned int steps_per_lambda,
        const double       end,
        const Visit       &visit) const
    {
      SymmetricTensor<2, 3> C_v = unit_symmetric_tensor<3>();
      const double          dt  = lambda / steps_per_lambda;
      const auto n_steps = static_cast<unsigned int>(end * steps_per_lambda);
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          const double t = step * dt;
          Tensor<2, 3> F = unit_symmetric_tensor<3>();
          F[0][1]        = gamma(t);
          const auto r   = law.evaluate(F, theta, theta, C_v, dt, melt);
          C_v            = r.viscous_deformation;
          visit(t / lambda, cauchy_stress(r.piola_stress, F));
        }
    }
  };
} // namespace

int
main()
{
  const PhaseMixtureParameters parameters;
  const PhaseMixture           law(parameters);
  const Shear                  shear(law);
  const double                 G = shear.G, lambda = shear.lambda;
  const double                 eta = G * lambda;
  std::cout << "G_mel = " << std::setprecision(6) << G
            << " MPa, lambda = 2 eta_v / G = " << lambda
            << " ms, eta = G lambda = " << eta << " MPa ms" << std::endl;

  // Stress relaxation.
  {
    const double gamma_0 = 1e-4;
    double       error   = 0.0;
    shear.run([&](double) { return gamma_0; },
              500,
              5.0,
              [&](const double s, const Tensor<2, 3> &sigma) {
                error = std::max(error,
                                 std::abs(sigma[0][1] / (G * gamma_0) -
                                          std::exp(-s)));
              });
    std::cout << "stress relaxation, gamma_0 = 1e-4, to 5 lambda: max |sigma_xy"
                 " / (G gamma_0) - exp(-t / lambda)| = "
              << std::setprecision(2) << std::scientific << error
              << std::defaultfloat
              << ", within 1e-3: " << (error < 1e-3 ? "yes" : "NO")
              << std::endl;
  }

  // Start-up of shear at small Wi.
  {
    const double rate  = 1e-4 / lambda;
    double       error = 0.0;
    shear.run([&](const double t) { return rate * t; },
              500,
              5.0,
              [&](const double s, const Tensor<2, 3> &sigma) {
                error = std::max(error,
                                 std::abs(sigma[0][1] / (eta * rate) -
                                          (1.0 - std::exp(-s))));
              });
    std::cout << "start-up of shear, Wi = 1e-4, to 5 lambda: max |sigma_xy"
                 " / (eta gamma_dot) - (1 - exp(-t / lambda))| = "
              << std::setprecision(2) << std::scientific << error
              << std::defaultfloat
              << ", within 1e-3: " << (error < 1e-3 ? "yes" : "NO")
              << std::endl;
  }

  // Start-up at large Wi against the UCM model.
  std::cout << "start-up of shear against the upper-convected Maxwell model"
            << std::endl
            << "    Wi  t/lambda | sigma_xy/(eta gd)    UCM | N1/(eta gd Wi)"
               "    UCM"
            << std::endl;
  for (const double Wi : {0.1, 1.0, 3.0, 10.0})
    {
      const double rate = Wi / lambda;
      double       last = 0.0;
      try
        {
          shear.run([&](const double t) { return rate * t; },
                    200,
                    5.0,
                    [&](const double s, const Tensor<2, 3> &sigma) {
                      last                  = s;
                      const double reported = std::round(s * 200.0);
                      if (static_cast<int>(reported) % 50 != 0)
                        return;
                      const double decay = std::exp(-s);
                      std::cout
                        << std::fixed << std::setprecision(1) << std::setw(6)
                        << Wi << std::setw(10) << std::setprecision(2) << s
                        << " | " << std::setprecision(4) << std::setw(17)
                        << sigma[0][1] / (eta * rate) << std::setw(7)
                        << 1.0 - decay << " | " << std::setw(14)
                        << (sigma[0][0] - sigma[1][1]) / (eta * rate * Wi)
                        << std::setw(7) << 2.0 * (1.0 - (1.0 + s) * decay)
                        << std::defaultfloat << std::endl;
                    });
        }
      catch (const std::runtime_error &failure)
        {
          // Where the law stops (shown, not hidden: see doc).
          std::cout << "    Wi = " << Wi << ": after t = " << std::fixed
                    << std::setprecision(3) << last
                    << " lambda (gamma = " << std::setprecision(1) << Wi * last
                    << ") " << failure.what() << std::defaultfloat << std::endl;
        }
    }
}
