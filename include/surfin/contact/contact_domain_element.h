#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>

#include <array>

namespace surfin
{
  namespace contact
  {
    /// The state of a contact element in the active set of section 4.2.5.
    enum class ContactStatus
    {
      /// Open gap: no contribution.
      inactive,
      /// Normal contact with stick friction (4.40).
      stick,
      /// Normal contact with sliding friction (2.52); with mu = 0 the
      /// frictionless case.
      slip
    };

    /// Gaps, bulk tractions and multipliers of one contact element.
    struct ContactQuantities
    {
      /// (g_N)_3 and (g_T)_3 of (4.35), (4.36) at the present placements.
      double normal_gap     = 0.0;
      double tangential_gap = 0.0;
      /// t_N = n . sigma . n and t_T = t . sigma . n of the base body.
      double normal_traction     = 0.0;
      double tangential_traction = 0.0;
      /// lambda_N and lambda_T of (4.39), (4.40).
      double normal_multiplier     = 0.0;
      double tangential_multiplier = 0.0;
      /// The effective gaps of (4.46), 2 tau lambda.
      double effective_normal_gap     = 0.0;
      double effective_tangential_gap = 0.0;
    };

    /**
     * One linear triangle of the contact domain method (section 4.2; Oliver
     * et al. 2009, Hartmann et al. 2009): a base side a -> b on the boundary
     * of one body (the base body, on the left of a -> b as the boundary loops
     * are oriented, so that n = (t_y, -t_x) is its outward normal) and the
     * opposite node c on the other body (or on a far part of the same body,
     * self-contact).
     *
     * Kinematics on B_n (4.33)-(4.37): c projects onto the base side at xi
     * (fixed in the step); the gap vector is g = x_c - x_a - xi (x_b - x_a),
     * which is Delta F . G exactly for the affine map of the triangle, so no
     * inverse Jacobian of the (possibly flat or inverted) triangle enters.
     * (g_N)_3 = n . g, (g_T)_3 = t . g with the present base direction t.
     *
     * The multipliers are condensed as (4.39), (4.40) with the tractions of
     * the base body's element, tau = alpha_stab L / E_min (4.41), and the
     * element's virtual work (4.42)-(4.45) integrated exactly (4.38):
     * (L/2) [lambda_N delta g_N + lambda_T delta g_T] in stick,
     * (L/2) [lambda_N delta g_N + mu |lambda_N| sign(lambda_T) delta g_T] in
     * slip, with the full variations of the gaps (the thesis' (4.43) is the
     * part of delta g_N at g_T = 0). The tangent is exact: automatic
     * differentiation (Sacado) with respect to the placements and to the
     * bulk stress, which the caller chains to the bulk element's unknowns.
     */
    class ContactDomainElement
    {
    public:
      /**
       * @p X are the placements on B_n of a, b (base side) and c (opposite
       * node), @p alpha_stab and @p E_min those of (4.41).
       */
      ContactDomainElement(const std::array<dealii::Point<2>, 3> &X,
                           const double                           alpha_stab,
                           const double                           E_min);

      /// The base length L on B_n.
      double
      base_length() const
      {
        return L;
      }
      /// The normal gap H on B_n (negative where c is behind the base side).
      double
      initial_normal_gap() const
      {
        return H;
      }
      /// Where c projects onto the base side, in [0, 1] inside it.
      double
      projection() const
      {
        return xi;
      }
      /// tau of (4.41).
      double
      interior_penalty() const
      {
        return tau;
      }

      /**
       * Gaps, tractions and multipliers at the incremental displacements
       * @p du of a, b, c and the (in-plane Cauchy) stress @p sigma of the
       * base body's element.
       */
      ContactQuantities
      evaluate(const std::array<dealii::Tensor<1, 2>, 3> &du,
               const dealii::SymmetricTensor<2, 2>       &sigma) const;

      /**
       * The status the effective gaps (4.46) indicate: inactive where
       * g_N^eff >= 0, stick where |g_T^eff| < mu |g_N^eff|, else slip.
       * Where an indicator is within @p tolerance (a length) of its switch,
       * the @p previous status stays: there both give the same forces up to
       * round-off, and an element at the edge of the contact zone (or at a
       * corner that touches the other body's side) would otherwise switch
       * from one Newton iteration to the next.
       */
      static ContactStatus
      indicated_status(const ContactQuantities &quantities,
                       const double             mu,
                       const ContactStatus previous  = ContactStatus::inactive,
                       const double        tolerance = 0.0);

      /**
       * Residual contribution @p residual (6: x and y of a, b, c) for the
       * status @p status and friction coefficient @p mu, its derivative
       * @p d_residual_d_u (6 x 6) with respect to the displacements and
       * @p d_residual_d_sigma (6 x 3: sigma_xx, sigma_yy, sigma_xy) with
       * respect to the bulk stress. Inactive: all zero. In slip the
       * sliding traction points along @p slip_direction (+1 or -1) if it is
       * given, else along sign(lambda_T): a Newton iteration with a frozen
       * active set keeps the direction, so that its problem is smooth.
       */
      void
      assemble(const std::array<dealii::Tensor<1, 2>, 3> &du,
               const dealii::SymmetricTensor<2, 2>       &sigma,
               const ContactStatus                        status,
               const double                               mu,
               std::array<double, 6>                     &residual,
               dealii::FullMatrix<double>                &d_residual_d_u,
               dealii::FullMatrix<double>                &d_residual_d_sigma,
               const double slip_direction = 0.0) const;

    private:
      std::array<dealii::Point<2>, 3> X;
      double                          L;
      double                          H;
      double                          xi;
      double                          tau;
    };
  } // namespace contact
} // namespace surfin
