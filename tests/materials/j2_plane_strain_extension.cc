// J2 plasticity (4.50)-(4.65) under isochoric plane-strain extension
// F = diag(l, 1/l, 1), driven in 400 steps to ln l = 0.5 along
// ln l = 0.5 (step / 400)^2, so that the first steps (up to the yield strain
// ln l = sqrt(3) s0 / (6 mu) = 2.9e-4, steps 1-9) are elastic, against the
// closed-form solution of J2 flow with logarithmic elasticity and linear
// hardening (e.g. de Souza Neto, Peric, Owen, "Computational methods for
// plasticity", 2008, ch. 14: with the exponential map the return is radial
// in log-strain space):
//   elastic:  sigma_xx = -sigma_yy = 2 mu ln l,
//   plastic:  eps_p = (3 mu e - s0) / (3 mu + H), e = 2 |ln l| / sqrt(3),
//             sigma_xx = (s0 + H eps_p) / sqrt(3).
// The energies (4.61) and (3.24) are not logarithmic; their stresses differ
// from it by terms of the relative order of the elastic strain
// eps_e = sigma_xx / (2 mu) (at most 2e-3 here), so stresses are compared with
// a relative tolerance of 3 eps_e, plastic strains with 2e-3 (plastic flow at
// constant volume is exact with the exponential map, whatever the elastic
// law).
// Also checked after every plastic step: det F_p = 1 and Phi = 0 to
// 1e-12 mu (the return map stops where its residual, Phi / mu among them,
// is below 1e-13 or at its round-off floor; in the first small plastic
// steps after yield |Phi| reaches 2e-13 mu = 2e-10 s0).
#include <surfin/materials/j2_plasticity.h>

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace dealii;
using namespace surfin::materials;

int
main()
{
  const double mu = 80.0, K = 160.0, s0 = 0.08, H = 0.8;
  HardeningLaw hardening;
  hardening.type                 = HardeningLaw::Type::linear;
  hardening.initial_yield_stress = s0;
  hardening.hardening_modulus    = H;

  for (const auto energy :
       {ElasticEnergy::neo_hooke, ElasticEnergy::abaqus_neo_hooke})
    {
      std::cout << (energy == ElasticEnergy::neo_hooke ? "energy (4.61)"
                                                       : "energy (3.24)")
                << std::endl;
      const J2Plasticity law(energy, K, mu, hardening);
      PlasticState       state;
      const unsigned int n_steps = 400;
      double worst_stress = 0, worst_strain = 0, worst_det = 0, worst_phi = 0,
             worst_elastic   = 0;
      unsigned int n_plastic = 0, n_elastic_checked = 0;
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          const double ln_l =
            0.5 * static_cast<double>(step * step) / (n_steps * n_steps);
          const double l = std::exp(ln_l);
          Tensor<2, 3> F;
          F[0][0] = l, F[1][1] = 1 / l, F[2][2] = 1;
          PlasticState updated;
          Tensor<2, 3> P;
          const bool   plastic     = law.update(F, state, updated, P, nullptr);
          state                    = updated;
          const Tensor<2, 3> sigma = P * transpose(F) / determinant(F);

          const double e = 2 * ln_l / std::sqrt(3.0);
          const double eps_p_cf =
            std::max(0.0, (3 * mu * e - s0) / (3 * mu + H));
          const double sigma_cf =
            eps_p_cf > 0 ? (s0 + H * eps_p_cf) / std::sqrt(3.0) : 2 * mu * ln_l;
          if (eps_p_cf == 0)
            {
              ++n_elastic_checked;
              worst_elastic =
                std::max(worst_elastic,
                         std::max(std::abs(sigma[0][0] / sigma_cf - 1),
                                  std::abs(-sigma[1][1] / sigma_cf - 1)));
            }
          else if (eps_p_cf > 1e-3)
            {
              worst_stress =
                std::max(worst_stress,
                         std::max(std::abs(sigma[0][0] / sigma_cf - 1),
                                  std::abs(-sigma[1][1] / sigma_cf - 1)) /
                           (3 * sigma_cf / (2 * mu)));
              worst_strain =
                std::max(worst_strain, std::abs(state.eps_p / eps_p_cf - 1));
            }
          if (plastic)
            {
              ++n_plastic;
              worst_det =
                std::max(worst_det, std::abs(determinant(state.F_p) - 1));
              worst_phi = std::max(worst_phi,
                                   std::abs(law.yield_function(F, state)) / mu);
            }
          if (step % 100 == 0 || step == 9 || step == 10)
            std::cout << "  ln l = " << ln_l
                      << ": eps_p = " << std::setprecision(4) << state.eps_p
                      << " (closed form " << eps_p_cf
                      << "), sigma_xx = " << sigma[0][0] << " (closed form "
                      << sigma_cf << ")" << std::setprecision(6) << std::endl;
        }
      std::cout << "  plastic steps: " << n_plastic << std::endl
                << "  elastic steps checked: " << n_elastic_checked << std::endl
                << "  elastic stress within 2e-3 of 2 mu ln l: "
                << (worst_elastic < 2e-3 ? "yes" : "no") << std::endl
                << "  plastic stress within 3 eps_e of the closed form: "
                << (worst_stress < 1 ? "yes" : "no") << std::endl
                << "  eps_p within 2e-3 of the closed form: "
                << (worst_strain < 2e-3 ? "yes" : "no") << std::endl
                << "  |det F_p - 1| < 1e-12 after every step: "
                << (worst_det < 1e-12 ? "yes" : "no") << std::endl
                << "  |Phi| / mu < 1e-12 after every plastic step: "
                << (worst_phi < 1e-12 ? "yes" : "no") << std::endl;
    }
}
