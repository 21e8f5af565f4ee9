#include <surfin/contact/contact_domain_element.h>

#include <Sacado.hpp>

#include <cmath>
#include <stdexcept>

namespace surfin
{
  namespace contact
  {
    namespace
    {
      /**
       * The gaps of (4.35), (4.36) at the present placements @p x of a, b,
       * c, and their derivatives with respect to the placements (x and y of
       * a, b, c). With l = x_b - x_a and w = x_c - x_a:
       * g_N = n . w = (l_y w_x - l_x w_y) / |l| (twice the signed area over
       * the base length: independent of xi), g_T = t . w - xi |l|.
       */
      template <typename Number>
      void
      gaps(const std::array<std::array<Number, 2>, 3> &x,
           const double                                xi,
           Number                                     &g_N,
           Number                                     &g_T,
           std::array<Number, 6>                      &dg_N,
           std::array<Number, 6>                      &dg_T)
      {
        const Number l_x = x[1][0] - x[0][0], l_y = x[1][1] - x[0][1];
        const Number w_x = x[2][0] - x[0][0], w_y = x[2][1] - x[0][1];
        const Number length = std::sqrt(l_x * l_x + l_y * l_y);
        const Number t_x = l_x / length, t_y = l_y / length;
        const Number cross = l_y * w_x - l_x * w_y;
        const Number dot   = l_x * w_x + l_y * w_y;
        g_N                = cross / length;
        g_T                = dot / length - xi * length;

        // With respect to l and w.
        const Number dN_dl_x = -w_y / length - g_N * t_x / length;
        const Number dN_dl_y = w_x / length - g_N * t_y / length;
        const Number dN_dw_x = t_y, dN_dw_y = -t_x;
        const Number dT_dl_x =
          w_x / length - dot * t_x / (length * length) - xi * t_x;
        const Number dT_dl_y =
          w_y / length - dot * t_y / (length * length) - xi * t_y;
        const Number dT_dw_x = t_x, dT_dw_y = t_y;

        // x_a enters l and w with -1, x_b only l, x_c only w.
        dg_N[0] = -dN_dl_x - dN_dw_x;
        dg_N[1] = -dN_dl_y - dN_dw_y;
        dg_N[2] = dN_dl_x;
        dg_N[3] = dN_dl_y;
        dg_N[4] = dN_dw_x;
        dg_N[5] = dN_dw_y;
        dg_T[0] = -dT_dl_x - dT_dw_x;
        dg_T[1] = -dT_dl_y - dT_dw_y;
        dg_T[2] = dT_dl_x;
        dg_T[3] = dT_dl_y;
        dg_T[4] = dT_dw_x;
        dg_T[5] = dT_dw_y;
      }


      /// t_N = n . sigma . n and t_T = t . sigma . n with the base
      /// direction of @p x.
      template <typename Number>
      void
      tractions(const std::array<std::array<Number, 2>, 3> &x,
                const std::array<Number, 3>                &sigma,
                Number                                     &t_N,
                Number                                     &t_T)
      {
        const Number l_x = x[1][0] - x[0][0], l_y = x[1][1] - x[0][1];
        const Number length = std::sqrt(l_x * l_x + l_y * l_y);
        const Number t_x = l_x / length, t_y = l_y / length;
        const Number n_x = t_y, n_y = -t_x;
        const Number s_n_x = sigma[0] * n_x + sigma[2] * n_y;
        const Number s_n_y = sigma[2] * n_x + sigma[1] * n_y;
        t_N                = n_x * s_n_x + n_y * s_n_y;
        t_T                = t_x * s_n_x + t_y * s_n_y;
      }
    } // namespace


    ContactDomainElement::ContactDomainElement(
      const std::array<dealii::Point<2>, 3> &X,
      const double                           alpha_stab,
      const double                           E_min)
        : X(X)
    {
      const dealii::Tensor<1, 2> l = X[1] - X[0];
      L                            = l.norm();
      if (!(L > 0.0))
        throw std::invalid_argument(
          "contact element with a base side of zero length");
      const dealii::Tensor<1, 2> w = X[2] - X[0];
      xi                           = (l * w) / (L * L);
      H                            = (l[1] * w[0] - l[0] * w[1]) / L;
      tau                          = alpha_stab * L / E_min;
    }


    ContactQuantities
    ContactDomainElement::evaluate(
      const std::array<dealii::Tensor<1, 2>, 3> &du,
      const dealii::SymmetricTensor<2, 2>       &sigma) const
    {
      std::array<std::array<double, 2>, 3> x;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int c = 0; c < 2; ++c)
          x[a][c] = X[a][c] + du[a][c];
      ContactQuantities     q;
      std::array<double, 6> dg_N, dg_T;
      gaps(x, xi, q.normal_gap, q.tangential_gap, dg_N, dg_T);
      tractions(x,
                {{sigma[0][0], sigma[1][1], sigma[0][1]}},
                q.normal_traction,
                q.tangential_traction);
      q.normal_multiplier = q.normal_gap / (2.0 * tau) + q.normal_traction;
      q.tangential_multiplier =
        q.tangential_gap / (2.0 * tau) + q.tangential_traction;
      q.effective_normal_gap     = 2.0 * tau * q.normal_multiplier;
      q.effective_tangential_gap = 2.0 * tau * q.tangential_multiplier;
      return q;
    }


    ContactStatus
    ContactDomainElement::indicated_status(const ContactQuantities &q,
                                           const double             mu,
                                           const ContactStatus      previous,
                                           const double             tolerance)
    {
      const double normal = q.effective_normal_gap;
      if (std::abs(normal) <= tolerance)
        {
          if (previous == ContactStatus::inactive)
            return previous;
        }
      else if (normal > 0.0)
        return ContactStatus::inactive;
      const double slip_function =
        std::abs(q.effective_tangential_gap) - mu * std::abs(normal);
      if (std::abs(slip_function) <= tolerance &&
          previous != ContactStatus::inactive)
        return previous;
      return slip_function < 0.0 ? ContactStatus::stick : ContactStatus::slip;
    }


    void
    ContactDomainElement::assemble(
      const std::array<dealii::Tensor<1, 2>, 3> &du,
      const dealii::SymmetricTensor<2, 2>       &sigma,
      const ContactStatus                        status,
      const double                               mu,
      std::array<double, 6>                     &residual,
      dealii::FullMatrix<double>                &d_residual_d_u,
      dealii::FullMatrix<double>                &d_residual_d_sigma,
      const double                               slip_direction) const
    {
      residual.fill(0.0);
      d_residual_d_u.reinit(6, 6);
      d_residual_d_sigma.reinit(6, 3);
      if (status == ContactStatus::inactive)
        return;

      // Independent variables: the six placements, then the three stress
      // components.
      using AD = Sacado::Fad::SFad<double, 9>;
      std::array<std::array<AD, 2>, 3> x;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int c = 0; c < 2; ++c)
          x[a][c] = AD(9, 2 * a + c, X[a][c] + du[a][c]);
      const std::array<AD, 3> s = {
        {AD(9, 6, sigma[0][0]), AD(9, 7, sigma[1][1]), AD(9, 8, sigma[0][1])}};

      AD                g_N, g_T, t_N, t_T;
      std::array<AD, 6> dg_N, dg_T;
      gaps(x, xi, g_N, g_T, dg_N, dg_T);
      tractions(x, s, t_N, t_T);
      const AD lambda_N = g_N / (2.0 * tau) + t_N;
      AD       lambda_T = g_T / (2.0 * tau) + t_T;
      if (status == ContactStatus::slip)
        {
          // (2.52): the sliding traction mu |lambda_N| sign(lambda_T).
          const double sign = slip_direction != 0.0  ? slip_direction
                              : lambda_T.val() < 0.0 ? -1.0
                                                     : 1.0;
          lambda_T          = mu * sign * std::abs(lambda_N);
        }

      for (unsigned int i = 0; i < 6; ++i)
        {
          const AD r  = 0.5 * L * (lambda_N * dg_N[i] + lambda_T * dg_T[i]);
          residual[i] = r.val();
          for (unsigned int j = 0; j < 6; ++j)
            d_residual_d_u(i, j) = r.dx(j);
          for (unsigned int j = 0; j < 3; ++j)
            d_residual_d_sigma(i, j) = r.dx(6 + j);
        }
    }
  } // namespace contact
} // namespace surfin
