// One contact-domain triangle (thesis 4.2): the gaps of (4.35), (4.36) in
// a configuration where they are known by hand, the multipliers (4.39),
// (4.40) and effective gaps (4.46) with the status they indicate, the
// forces of a closed contact under a uniform bulk pressure (the traction
// passes to the nodes as a consistent edge load: (L/2) p split 1 - xi : xi
// on the base side), zero net force (translation invariance), and the
// tangent (with respect to the displacements and to the bulk stress) against
// central finite differences in stick and in slip.
#include <surfin/contact/contact_domain_element.h>

#include <cmath>
#include <iomanip>
#include <iostream>

using namespace dealii;
using namespace surfin::contact;

namespace
{
  const char *
  status_name(const ContactStatus status)
  {
    switch (status)
      {
        case ContactStatus::inactive:
          return "inactive";
        case ContactStatus::stick:
          return "stick";
        default:
          return "slip";
      }
  }


  void
  check_tangent(const ContactDomainElement        &element,
                const std::array<Tensor<1, 2>, 3> &du,
                const SymmetricTensor<2, 2>       &sigma,
                const ContactStatus                status,
                const double                       mu)
  {
    std::array<double, 6> r, r_plus, r_minus;
    FullMatrix<double>    K, K_sigma, unused_u, unused_s;
    element.assemble(du, sigma, status, mu, r, K, K_sigma);

    const double h         = 1e-7;
    double       max_error = 0, max_entry = 0;
    for (unsigned int j = 0; j < 9; ++j)
      {
        auto du_plus = du, du_minus = du;
        auto s_plus = sigma, s_minus = sigma;
        if (j < 6)
          du_plus[j / 2][j % 2] += h, du_minus[j / 2][j % 2] -= h;
        else
          {
            const unsigned int row = j == 6 ? 0 : j == 7 ? 1 : 0;
            const unsigned int col = j == 6 ? 0 : j == 7 ? 1 : 1;
            s_plus[row][col] += h;
            s_minus[row][col] -= h;
          }
        element.assemble(
          du_plus, s_plus, status, mu, r_plus, unused_u, unused_s);
        element.assemble(
          du_minus, s_minus, status, mu, r_minus, unused_u, unused_s);
        for (unsigned int i = 0; i < 6; ++i)
          {
            const double fd    = (r_plus[i] - r_minus[i]) / (2 * h);
            const double exact = j < 6 ? K(i, j) : K_sigma(i, j - 6);
            max_error          = std::max(max_error, std::abs(fd - exact));
            max_entry          = std::max(max_entry, std::abs(exact));
          }
      }
    double net[2] = {r[0] + r[2] + r[4], r[1] + r[3] + r[5]};
    std::cout << status_name(status) << " (mu = " << mu
              << "): tangent = finite difference to 1e-6 relative: "
              << (max_error <= 1e-6 * max_entry ? "yes" : "no")
              << ", net force zero to 1e-12: "
              << (std::abs(net[0]) + std::abs(net[1]) <
                      1e-12 * (std::abs(r[4]) + std::abs(r[5]))
                    ? "yes"
                    : "no")
              << std::endl;
  }
} // namespace

int
main()
{
  std::cout << std::setprecision(6);
  // The base side on the top of a body below it: a -> b runs in -x with the
  // body on its left (below), so the outward normal is +y. c lies 0.1 above
  // the base and projects onto it at x = 0.5, xi = 0.75.
  const double                  alpha_stab = 0.01, E = 2.0e6;
  const std::array<Point<2>, 3> X = {
    {Point<2>(2.0, 0.0), Point<2>(0.0, 0.0), Point<2>(0.5, 0.1)}};
  const ContactDomainElement element(X, alpha_stab, E);
  std::cout << "L = " << element.base_length()
            << ", H = " << element.initial_normal_gap()
            << ", xi = " << element.projection()
            << ", tau / (alpha_stab L / E) = "
            << element.interior_penalty() / (alpha_stab * 2.0 / E) << std::endl;

  // c moved to (0.6, -0.01): 0.01 behind the base, 0.1 along -x from its
  // projection, so g_N = -0.01 and g_T = t . g = -0.1 (t = -x).
  std::array<Tensor<1, 2>, 3> du;
  du[2][0] = 0.1, du[2][1] = -0.11;
  SymmetricTensor<2, 2> sigma;
  sigma[0][0] = -3.0e4, sigma[1][1] = -1.0e5, sigma[0][1] = 2.0e3;
  const ContactQuantities q = element.evaluate(du, sigma);
  std::cout << "g_N = " << q.normal_gap
            << " (hand: -0.01), g_T = " << q.tangential_gap << " (hand: -0.1)"
            << std::endl;
  std::cout << "t_N = " << q.normal_traction
            << " (sigma_yy), t_T = " << q.tangential_traction << " (-sigma_xy)"
            << std::endl;
  std::cout << "lambda_N 2 tau = "
            << 2 * element.interior_penalty() * q.normal_multiplier
            << " = g_N^eff = " << q.effective_normal_gap << std::endl;
  for (const double mu : {0.0, 0.01, 10.0})
    std::cout << "status at mu = " << mu << ": "
              << status_name(ContactDomainElement::indicated_status(q, mu))
              << std::endl;
  SymmetricTensor<2, 2> tension;
  tension[1][1] = 1.0e3;
  std::array<Tensor<1, 2>, 3> apart;
  apart[2][1] = 0.05;
  std::cout << "open gap under tension: "
            << status_name(ContactDomainElement::indicated_status(
                 element.evaluate(apart, tension), 0.3))
            << std::endl;

  // Closed contact, g = 0 (c on the base side), uniform pressure p: lambda_N
  // = t_N = -p, and the nodal residuals are the consistent load of the
  // traction -p n over half the base: (L/2) p on c (pushing it away, the
  // residual -(L/2) p n), split 1 - xi : xi onto a and b.
  {
    std::array<Tensor<1, 2>, 3> closed;
    closed[2][1]            = -0.1;
    const double          p = 1.0e5;
    SymmetricTensor<2, 2> pressure;
    pressure[0][0] = pressure[1][1] = -p;
    std::array<double, 6> r;
    FullMatrix<double>    K, K_sigma;
    element.assemble(closed, pressure, ContactStatus::slip, 0.0, r, K, K_sigma);
    std::cout << "closed, uniform pressure: r_y / ((L/2) p) at a, b, c = "
              << r[1] / p << " " << r[3] / p << " " << r[5] / p
              << " (hand: 0.25 0.75 -1), r_x = " << r[0] << " " << r[2] << " "
              << r[4] << std::endl;
  }

  // Slip: at the opposite node the tangential force is mu times the
  // normal one (Coulomb).
  {
    std::array<double, 6> r;
    FullMatrix<double>    K, K_sigma;
    element.assemble(du, sigma, ContactStatus::slip, 0.3, r, K, K_sigma);
    std::cout << "slip at mu = 0.3: |r_x| / |r_y| at c = "
              << std::abs(r[4] / r[5]) << std::endl;
  }

  check_tangent(element, du, sigma, ContactStatus::stick, 0.3);
  check_tangent(element, du, sigma, ContactStatus::slip, 0.3);
  check_tangent(element, du, sigma, ContactStatus::slip, 0.0);
  std::array<double, 6> r;
  FullMatrix<double>    K, K_sigma;
  element.assemble(du, sigma, ContactStatus::inactive, 0.3, r, K, K_sigma);
  std::cout << "inactive: residual and tangent zero: "
            << (r == std::array<double, 6>{} && K.frobenius_norm() == 0.0
                  ? "yes"
                  : "no")
            << std::endl;
}
