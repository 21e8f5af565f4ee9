// The bulk stress the contact domain method couples its multipliers to
// (ElementKernel::centre_stress, thesis 4.2.3): its derivatives with respect
// to the corner unknowns equal central finite differences (TRI3 and P1P1,
// Neo-Hooke and J2 plasticity in plastic flow, from a history F_n), and in a
// homogeneous uniaxial state it is the stress of the law (sigma_yy of a
// Neo-Hooke body compressed by 5 % with nu = 0, against the closed form).
#include <surfin/solid/element_kernel.h>

#include "tangent_test_material.h"

#include <cmath>
#include <iostream>

using namespace dealii;
using namespace surfin::solid;

namespace
{
  ElementKernel
  make_kernel(const ElementType type, const bool plastic)
  {
    ElementSettings settings;
    settings.type       = type;
    const auto material = test_tools::tangent_test_material(plastic);
    settings.material   = surfin::materials::SolidMaterial(material);
    return ElementKernel(settings);
  }


  void
  check_derivatives(const ElementType type, const bool plastic)
  {
    const ElementKernel           kernel = make_kernel(type, plastic);
    const std::array<Point<2>, 3> X      = {
           {Point<2>(0.1, 0.0), Point<2>(1.2, 0.2), Point<2>(0.3, 0.9)}};
    QuadratureHistory history;
    Tensor<2, 3>      F_n;
    F_n[0][0] = 1.05, F_n[0][1] = 0.2, F_n[1][0] = -0.03, F_n[1][1] = 0.93,
    F_n[2][2]         = 1.0;
    history.F_history = type == ElementType::p1p1
                          ? std::cbrt(0.98 / determinant(F_n)) * F_n
                          : F_n;
    if (plastic)
      {
        history.plastic.F_p[0][0] = 1.02, history.plastic.F_p[0][1] = 0.03,
        history.plastic.F_p[1][1] = 1 / 1.02;
        history.plastic.eps_p     = 0.05;
      }
    std::array<Tensor<1, 2>, 3> du;
    std::array<double, 3>       phi;
    for (unsigned int a = 0; a < 3; ++a)
      {
        du[a][0] = 0.02 * std::sin(1.7 * a + 0.3);
        du[a][1] = 0.03 * std::cos(0.8 * a);
        phi[a]   = 0.97 + 0.01 * a;
      }

    SymmetricTensor<2, 2>                               sigma;
    std::array<std::array<SymmetricTensor<2, 2>, 3>, 3> d_sigma;
    kernel.centre_stress(X, history, du, phi, sigma, &d_sigma);

    const double h         = 1e-7;
    double       max_error = 0, max_entry = 0;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int c = 0; c < 3; ++c)
        {
          if (c == 2 && type != ElementType::p1p1)
            continue;
          auto du_plus = du, du_minus = du;
          auto phi_plus = phi, phi_minus = phi;
          if (c < 2)
            du_plus[a][c] += h, du_minus[a][c] -= h;
          else
            phi_plus[a] += h, phi_minus[a] -= h;
          SymmetricTensor<2, 2> s_plus, s_minus;
          kernel.centre_stress(X, history, du_plus, phi_plus, s_plus, nullptr);
          kernel.centre_stress(
            X, history, du_minus, phi_minus, s_minus, nullptr);
          const SymmetricTensor<2, 2> fd = (s_plus - s_minus) / (2 * h);
          max_error = std::max(max_error, (fd - d_sigma[a][c]).norm());
          max_entry = std::max(max_entry, d_sigma[a][c].norm());
        }
    std::cout << element_type_name(type)
              << (plastic ? " J2 plasticity" : " Neo-Hooke")
              << ": d sigma = finite difference to 1e-6 relative: "
              << (max_error <= 1e-6 * max_entry ? "yes" : "no") << std::endl;
  }


  void
  check_uniaxial(const ElementType type)
  {
    // nu = 0: K = 2 G / 3. Neo-Hooke (4.24) in plane strain with the
    // lateral stretch 1 (sigma_xx = 0 there for nu = 0 is not exact for the
    // compressible law, so both stresses are compared with its closed
    // form): F = diag(1, s, 1), J = s.
    ElementSettings settings;
    settings.type = type;
    surfin::materials::SolidMaterialParameters material;
    material.law = std::make_shared<surfin::materials::NeoHookeLaw>(
      surfin::materials::ElasticModuli{2.0 / 3.0 * 1.0e6, 1.0e6});
    settings.material = surfin::materials::SolidMaterial(material);
    const ElementKernel kernel(settings);

    const std::array<Point<2>, 3> X = {
      {Point<2>(0.0, 0.0), Point<2>(1.0, 0.0), Point<2>(0.0, 2.0)}};
    const double                s = 0.95;
    std::array<Tensor<1, 2>, 3> du;
    du[2][1]                        = (s - 1.0) * 2.0;
    const std::array<double, 3> phi = {{s, s, s}};
    SymmetricTensor<2, 2>       sigma;
    kernel.centre_stress(X, QuadratureHistory(), du, phi, sigma, nullptr);

    Tensor<2, 3> F;
    F[0][0] = 1.0, F[1][1] = s, F[2][2] = 1.0;
    const Tensor<2, 3> P         = settings.material.piola_stress(F, {});
    const Tensor<2, 3> reference = P * transpose(F) / s;
    std::cout << element_type_name(type)
              << " uniaxial: sigma_yy / E = " << sigma[1][1] / 2.0e6
              << ", closed form " << reference[1][1] / 2.0e6
              << ", equal to 1e-12: "
              << (std::abs(sigma[1][1] - reference[1][1]) < 1e-12 * 1e6 &&
                      std::abs(sigma[0][0] - reference[0][0]) < 1e-12 * 1e6
                    ? "yes"
                    : "no")
              << std::endl;
  }
} // namespace

int
main()
{
  for (const bool plastic : {false, true})
    {
      check_derivatives(ElementType::tri3, plastic);
      check_derivatives(ElementType::p1p1, plastic);
    }
  check_uniaxial(ElementType::tri3);
  check_uniaxial(ElementType::p1p1);
}
