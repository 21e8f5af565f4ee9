// det F_p = 1 survives many plastic steps of a general, rotating
// deformation path (exponential map (4.60)); the plastic strain grows
// monotonically and the consistency condition Phi = 0 holds after every
// plastic step, for all three hardening laws.
#include "j2_test_laws.h"

#include <cmath>
#include <iostream>

using namespace dealii;
using namespace surfin::materials;

int
main()
{
  const auto   laws  = j2_test::hardening_laws(0.5);
  unsigned int index = 0;
  for (const HardeningLaw &hardening : laws)
    {
      const J2Plasticity law(ElasticEnergy::neo_hooke, 164.2, 79.7, hardening);
      PlasticState       state;
      double             worst_det = 0, worst_phi = 0;
      bool               monotone  = true;
      unsigned int       n_plastic = 0;
      const unsigned int n_steps   = 2000;
      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          const double t = double(step) / n_steps;
          // Simple shear to gamma = 3 and stretching, followed by a rotation.
          Tensor<2, 3> S, R;
          S[0][0] = 1 + 0.3 * t, S[0][1] = 3 * t, S[1][1] = 1 / (1 + 0.3 * t),
          S[2][2] = 1, S[0][2] = 0.2 * t;
          const double a = 2.0 * t;
          R[0][0] = std::cos(a), R[0][1] = -std::sin(a), R[1][0] = std::sin(a),
          R[1][1] = std::cos(a), R[2][2] = 1;
          const Tensor<2, 3> F = R * S;
          PlasticState       updated;
          Tensor<2, 3>       P;
          if (law.update(F, state, updated, P, nullptr))
            {
              ++n_plastic;
              worst_phi = std::max(worst_phi,
                                   std::abs(law.yield_function(F, updated)) /
                                     hardening.yield_stress(updated.eps_p));
            }
          monotone  = monotone && updated.eps_p >= state.eps_p;
          state     = updated;
          worst_det = std::max(worst_det, std::abs(determinant(state.F_p) - 1));
        }
      std::cout << j2_test::hardening_names[index++] << ": plastic steps "
                << n_plastic
                << ", eps_p = " << std::round(state.eps_p * 1000) / 1000
                << ", |det F_p - 1| < 1e-12: "
                << (worst_det < 1e-12 ? "yes" : "no")
                << ", |Phi|/sigma_y < 1e-10: "
                << (worst_phi < 1e-10 ? "yes" : "no")
                << ", eps_p monotone: " << (monotone ? "yes" : "no")
                << std::endl;
    }
}
