// The consistent tangent (4.65) of the J2 plasticity against central finite
// differences of the stress (each evaluation a full return map from the
// same old state), in an elastic and a plastic state and in plastic states
// with two equal principal stretches, for both elastic
// energies and the three hardening laws; the Mandel stresses (4.62) and of
// (3.24) against 2 C_e dpsi_e/dC_e by central differences of the energy; and
// the Piola stress the library computes in closed form (M = a C_e + b I,
// P = F_e^-T M F_p^-T) against dpsi_e(C_e(F))/dF, C_e = F_p^-T F^T F F_p^-1,
// by central differences of the energy, at a plastic deformation F_p != I.
#include "j2_test_laws.h"

#include <cmath>
#include <iostream>

using namespace dealii;
using namespace surfin::materials;

namespace
{
  Tensor<2, 3>
  deformation(const double scale)
  {
    Tensor<2, 3> F;
    const double values[3][3] = {{0.11, 0.23, 0.0},
                                 {-0.07, -0.09, 0.0},
                                 {0.0, 0.0, 0.0}};
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        F[i][j] = (i == j ? 1.0 : 0.0) + scale * values[i][j];
    return F;
  }

  double
  tangent_error(const J2Plasticity &law,
                const Tensor<2, 3> &F,
                const PlasticState &old,
                bool               &plastic)
  {
    PlasticState updated;
    Tensor<2, 3> P;
    Tensor<4, 3> A;
    plastic          = law.update(F, old, updated, P, &A);
    const double h   = 1e-6;
    double       err = 0, norm = 0;
    for (unsigned int k = 0; k < 3; ++k)
      for (unsigned int L = 0; L < 3; ++L)
        {
          Tensor<2, 3> F_plus = F, F_minus = F, P_plus, P_minus;
          F_plus[k][L] += h;
          F_minus[k][L] -= h;
          law.update(F_plus, old, updated, P_plus, nullptr);
          law.update(F_minus, old, updated, P_minus, nullptr);
          const Tensor<2, 3> dP = (P_plus - P_minus) / (2 * h);
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int J = 0; J < 3; ++J)
              {
                err += std::pow(A[i][J][k][L] - dP[i][J], 2);
                norm += std::pow(dP[i][J], 2);
              }
        }
    return std::sqrt(err / norm);
  }


  /// d f / d X_ij by central differences (step 1e-6) of the scalar @p f.
  template <typename Function>
  Tensor<2, 3>
  central_difference(const Function &f, const Tensor<2, 3> &X)
  {
    const double h = 1e-6;
    Tensor<2, 3> derivative;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        {
          Tensor<2, 3> X_plus = X, X_minus = X;
          X_plus[i][j] += h;
          X_minus[i][j] -= h;
          derivative[i][j] = (f(X_plus) - f(X_minus)) / (2 * h);
        }
    return derivative;
  }
} // namespace

int
main()
{
  const auto laws = j2_test::hardening_laws(2.0);

  for (const auto energy :
       {ElasticEnergy::neo_hooke, ElasticEnergy::abaqus_neo_hooke})
    {
      const char *energy_name =
        energy == ElasticEnergy::neo_hooke ? "(4.61)" : "(3.24)";
      // Mandel stress against the derivative of the energy.
      {
        const J2Plasticity law(energy, 164.2, 79.7, laws[0]);
        Tensor<2, 3>       F       = deformation(1.5);
        F[2][2]                    = 1.08;
        const Tensor<2, 3> C       = transpose(F) * F;
        const Tensor<2, 3> M       = law.mandel_stress(C);
        const Tensor<2, 3> dpsi_dC = central_difference(
          [&](const Tensor<2, 3> &X) { return law.elastic_energy(X); }, C);
        const Tensor<2, 3> M_energy = 2.0 * C * dpsi_dC;
        const Tensor<2, 3> I(unit_symmetric_tensor<3>());
        // The library's P at an isochoric F_p against the energy.
        PlasticState state;
        state.F_p = deformation(0.4);
        state.F_p /= std::cbrt(determinant(state.F_p));
        const Tensor<2, 3> G        = invert(state.F_p);
        const Tensor<2, 3> P        = law.piola_stress(F, state);
        const Tensor<2, 3> P_energy = central_difference(
          [&](const Tensor<2, 3> &X) {
            const Tensor<2, 3> F_e = X * G;
            return law.elastic_energy(transpose(F_e) * F_e);
          },
          F);
        std::cout << "energy " << energy_name << ": M = 2 C dpsi/dC to 1e-7: "
                  << ((M - M_energy).norm() < 1e-7 * M.norm() ? "yes" : "no")
                  << ", stress free at C = I: "
                  << (law.mandel_stress(I).norm() < 1e-12 ? "yes" : "no")
                  << ", P = dpsi_e/dF at F_p != I to 1e-7: "
                  << ((P - P_energy).norm() < 1e-7 * P.norm() ? "yes" : "no")
                  << std::endl;
      }
      for (unsigned int h = 0; h < 3; ++h)
        {
          const J2Plasticity law(energy, 164.2, 79.7, laws[h]);
          // A plastic history: two steps of the path first.
          PlasticState state, updated;
          Tensor<2, 3> P;
          law.update(deformation(0.5), state, updated, P, nullptr);
          state = updated;
          law.update(deformation(1.0), state, updated, P, nullptr);
          state = updated;
          bool         plastic_elastic, plastic_plastic;
          const double error_elastic =
            tangent_error(law, deformation(0.999), state, plastic_elastic);
          const double error_plastic =
            tangent_error(law, deformation(1.3), state, plastic_plastic);
          std::cout << "energy " << energy_name << ", "
                    << j2_test::hardening_names[h]
                    << " hardening: unloading step plastic: "
                    << (plastic_elastic ? "yes" : "no")
                    << ", tangent error < 1e-7: "
                    << (error_elastic < 1e-7 ? "yes" : "no")
                    << "; loading step plastic: "
                    << (plastic_plastic ? "yes" : "no")
                    << ", tangent error < 1e-7: "
                    << (error_plastic < 1e-7 ? "yes" : "no") << std::endl;
        }
      // Two equal principal stretches from the virgin state, where the
      // spectral tangent takes the limit of (tau_a - tau_b) / (lambda_a -
      // lambda_b): uniaxial stretch with the lateral directions fixed (the
      // plane-strain case of an element stretched along x), and the same
      // rotated by 30 deg, so that the equal pair is not aligned with the
      // axes.
      {
        const J2Plasticity law(energy, 164.2, 79.7, laws[0]);
        const double       angle = M_PI / 6.0;
        Tensor<2, 3>       Q;
        Q[0][0] = Q[1][1] = std::cos(angle);
        Q[0][1]           = -std::sin(angle);
        Q[1][0]           = std::sin(angle);
        Q[2][2]           = 1.0;
        Tensor<2, 3> F;
        F[0][0] = 1.05;
        F[1][1] = F[2][2] = 1.0;
        bool         plastic_aligned, plastic_rotated;
        const double error_aligned =
          tangent_error(law, F, PlasticState(), plastic_aligned);
        const double error_rotated = tangent_error(law,
                                                   Q * F * transpose(Q),
                                                   PlasticState(),
                                                   plastic_rotated);
        std::cout << "energy " << energy_name
                  << ", two equal principal stretches: plastic: "
                  << (plastic_aligned && plastic_rotated ? "yes" : "no")
                  << ", tangent error < 1e-7: "
                  << (std::max(error_aligned, error_rotated) < 1e-7 ? "yes"
                                                                    : "no")
                  << std::endl;
      }
    }
}
