// Derivatives of the melt/solid phase-mixture law (Algorithm 3) against
// central finite differences of the law itself: dP/dF, dP/dtheta,
// dr_mec/dF, dr_mec/dtheta, dc_0/dtheta and dk_0/dtheta, in the solid, in
// the melt range (both discretisations of the melt rate) and in the
// flowing melt, where the viscous local Newton iteration runs and the
// implicit-function derivative of C_v enters.
#include <surfin/materials/phase_mixture.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>

using namespace dealii;
using namespace surfin::materials;

namespace
{
  struct State
  {
    std::string           name;
    Tensor<2, 3>          F;
    double                theta, theta_old, dt;
    SymmetricTensor<2, 3> C_v_old;
    PartState             part;
  };

  Tensor<2, 3>
  deformation(const double scale)
  {
    // A plane-strain F (F_33 = 1) with stretch and shear.
    Tensor<2, 3> F;
    F[0][0] = 1.0 + 0.8 * scale;
    F[0][1] = 0.6 * scale;
    F[1][0] = -0.3 * scale;
    F[1][1] = 1.0 - 0.5 * scale;
    F[2][2] = 1.0;
    return F;
  }

  double
  relative_error(const double exact, const double approx, const double scale)
  {
    return std::abs(exact - approx) / scale;
  }

  void
  check(const PhaseMixture &law, const State &s)
  {
    const auto r =
      law.evaluate(s.F, s.theta, s.theta_old, s.C_v_old, s.dt, s.part);
    double P_scale = 0.0, r_scale = std::abs(r.thermal.heat_source);
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = 0; l < 3; ++l)
            P_scale = std::max(P_scale,
                               std::abs(r.piola_stress_derivative[i][j][k][l]));
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        r_scale =
          std::max(r_scale,
                   std::abs(r.heat_source_deformation_derivative[i][j]));

    // Derivatives in F.
    double       error_P_F = 0.0, error_r_F = 0.0;
    const double h_F = 1e-7;
    for (unsigned int k = 0; k < 3; ++k)
      for (unsigned int l = 0; l < 3; ++l)
        {
          Tensor<2, 3> F_plus = s.F, F_minus = s.F;
          F_plus[k][l] += h_F;
          F_minus[k][l] -= h_F;
          const auto plus =
            law.evaluate(F_plus, s.theta, s.theta_old, s.C_v_old, s.dt, s.part);
          const auto minus = law.evaluate(
            F_minus, s.theta, s.theta_old, s.C_v_old, s.dt, s.part);
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              error_P_F =
                std::max(error_P_F,
                         relative_error(r.piola_stress_derivative[i][j][k][l],
                                        (plus.piola_stress[i][j] -
                                         minus.piola_stress[i][j]) /
                                          (2.0 * h_F),
                                        P_scale));
          error_r_F =
            std::max(error_r_F,
                     relative_error(r.heat_source_deformation_derivative[k][l],
                                    (plus.thermal.heat_source -
                                     minus.thermal.heat_source) /
                                      (2.0 * h_F),
                                    r_scale));
        }

    // Derivatives in theta.
    const double h_T = 1e-4;
    const auto   plus =
      law.evaluate(s.F, s.theta + h_T, s.theta_old, s.C_v_old, s.dt, s.part);
    const auto minus =
      law.evaluate(s.F, s.theta - h_T, s.theta_old, s.C_v_old, s.dt, s.part);
    // Where a theta-derivative nearly vanishes (a phase fraction within
    // round-off of 0 or 1), the errors are measured against 1e-6 of the
    // quantity per kelvin: finite differences cannot resolve less.
    double error_P_T = 0.0, P_T_scale = 1e-6 * r.piola_stress.norm();
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        P_T_scale =
          std::max(P_T_scale,
                   std::abs(r.piola_stress_temperature_derivative[i][j]));
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        error_P_T =
          std::max(error_P_T,
                   relative_error(r.piola_stress_temperature_derivative[i][j],
                                  (plus.piola_stress[i][j] -
                                   minus.piola_stress[i][j]) /
                                    (2.0 * h_T),
                                  P_T_scale));
    const auto scalar_error = [&](const double exact,
                                  const double value,
                                  const double value_plus,
                                  const double value_minus) {
      return relative_error(exact,
                            (value_plus - value_minus) / (2.0 * h_T),
                            std::max(std::abs(exact), 1e-6 * std::abs(value)));
    };
    const double error_r_T = scalar_error(r.thermal.heat_source_derivative,
                                          r.thermal.heat_source,
                                          plus.thermal.heat_source,
                                          minus.thermal.heat_source);
    const double error_c_T = scalar_error(r.thermal.heat_capacity_derivative,
                                          r.thermal.heat_capacity,
                                          plus.thermal.heat_capacity,
                                          minus.thermal.heat_capacity);
    const double error_k_T =
      scalar_error(r.thermal.heat_conductivity_derivative,
                   r.thermal.heat_conductivity,
                   plus.thermal.heat_conductivity,
                   minus.thermal.heat_conductivity);

    const double worst = std::max(
      {error_P_F, error_r_F, error_P_T, error_r_T, error_c_T, error_k_T});
    std::cout << s.name << ": melt fraction " << std::setprecision(4)
              << r.thermal.melt_fraction << ", |P| " << std::setprecision(4)
              << r.piola_stress.norm() << " MPa, r_mec "
              << r.thermal.heat_source + 0.0 << " W/mm^3" << std::endl
              << "  derivatives match finite differences to 1e-5: "
              << (worst < 1e-5 ? "yes" : "NO") << std::endl;
    if (worst >= 1e-5)
      std::cout << "  dP/dF " << error_P_F << " dr/dF " << error_r_F
                << " dP/dtheta " << error_P_T << " dr/dtheta " << error_r_T
                << " dc/dtheta " << error_c_T << " dk/dtheta " << error_k_T
                << std::endl;
  }
} // namespace

int
main()
{
  PhaseMixtureParameters parameters;
  PhaseMixture           law(parameters);

  PartState plate, stream;
  plate.initial_phase        = PartState::InitialPhase::solid;
  plate.initial_temperature  = 25.0;
  stream.initial_phase       = PartState::InitialPhase::melt;
  stream.initial_temperature = 1738.0;

  // A viscous history with det C_v = 1.
  SymmetricTensor<2, 3> C_v;
  C_v[0][0] = 1.3;
  C_v[1][1] = 0.85;
  C_v[0][1] = 0.2;
  C_v[2][2] = 1.0 / (C_v[0][0] * C_v[1][1] - C_v[0][1] * C_v[0][1]);

  check(law,
        {"solid plate at 800 C",
         deformation(0.01),
         800.0,
         790.0,
         1e-3,
         unit_symmetric_tensor<3>(),
         plate});
  check(law,
        {"plate in the melt range at 1390 C",
         deformation(0.02),
         1390.0,
         1375.0,
         1e-3,
         C_v,
         plate});
  check(law,
        {"flowing stream melt at 1500 C",
         deformation(0.3),
         1500.0,
         1510.0,
         1e-4,
         C_v,
         stream});
  check(law,
        {"stream solidifying at 1410 C",
         deformation(0.1),
         1410.0,
         1430.0,
         1e-2,
         C_v,
         stream});

  parameters.transformation_rate =
    PhaseMixtureParameters::TransformationRate::tangent;
  PhaseMixture tangent_rate(parameters);
  std::cout << "melt rate of Algorithm 3 (tangent):" << std::endl;
  check(tangent_rate,
        {"plate in the melt range at 1390 C",
         deformation(0.02),
         1390.0,
         1375.0,
         1e-3,
         C_v,
         plate});
}
