#pragma once

#include <deal.II/base/array_view.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/materials/phase_mixture.h>
#include <surfin/thermal/surface_heat_loss.h>

#include <functional>
#include <vector>

namespace surfin
{
  namespace thermal
  {
    /// The material of the heat balance at quadrature point q: c_0, k_0
    /// and the heat source r (the transformation's and any external one)
    /// with their theta-derivatives, at the temperature theta after a step
    /// of time_step from old_theta.
    using HeatBalanceMaterial =
      std::function<materials::CaloricResponse(const unsigned int q,
                                               const double       theta,
                                               const double       old_theta,
                                               const double       time_step)>;

    /**
     * What one quadrature point adds to the implicit-Euler heat balance
     * (2.14)-(2.17) and its theta-theta tangent (2.27)-(2.29):
     *   r_C += [N_C c_0 (theta - theta_n) / dt + G_C . k_0 grad theta
     *           - N_C r] dV,
     * with N_C and G_C the value and the referential gradient of the shape
     * function of the temperature node C (G_C = F_n^T grad_{X_n} N_C in the
     * updated-Lagrangian form (2.20), grad N_C on a body at rest), grad
     * theta = sum_D theta_D G_D, dV the referential volume element (J_n^-1
     * dV_n, (2.19)) and @p material the response at theta. @p dofs holds
     * the index of each temperature node's unknown in @p residual and
     * @p tangent (tangent may be null).
     */
    template <int dim>
    void
    add_heat_balance_point(
      const dealii::ArrayView<const unsigned int>           &dofs,
      const dealii::ArrayView<const double>                 &N,
      const dealii::ArrayView<const dealii::Tensor<1, dim>> &G,
      const double                                           theta,
      const double                                           old_theta,
      const dealii::Tensor<1, dim>                          &grad_theta,
      const double                                           time_step,
      const materials::CaloricResponse                      &material,
      const double                                           dV,
      dealii::Vector<double>                                &residual,
      dealii::FullMatrix<double>                            *tangent);

    /**
     * Residual and tangent of the implicit-Euler heat balance (2.14)-(2.17)
     * on one cell of a body at rest (so the configurations B_n and B_0
     * coincide), with the Fourier flux Q = -k_0 grad theta (5.43):
     *   r_C = int N_C c_0 (theta - theta_n) / dt + grad N_C . k_0 grad theta
     *             - N_C r dV,
     * and its exact derivative in the nodal temperatures (c_0, k_0 and r
     * depend on theta). @p theta and @p old_theta are the cell's nodal
     * values in the order of @p fe_values' shape functions, which must be
     * those of a scalar element. The residual and the tangent (if not
     * null) are overwritten.
     */
    template <int dim>
    void
    heat_balance_cell(const dealii::FEValues<dim> &fe_values,
                      const std::vector<double>   &theta,
                      const std::vector<double>   &old_theta,
                      const double                 time_step,
                      const HeatBalanceMaterial   &material,
                      dealii::Vector<double>      &residual,
                      dealii::FullMatrix<double>  *tangent);

    /**
     * What one surface quadrature point adds to the surface term of (2.14),
     * (2.18), (2.30): r_C -= N_C Q_sur(theta) dA and its derivative, for
     * the temperature nodes with values @p N whose unknowns are @p dofs in
     * @p residual and @p tangent (which may be null).
     */
    void
    add_surface_heat_loss_point(
      const dealii::ArrayView<const unsigned int> &dofs,
      const dealii::ArrayView<const double>       &N,
      const double                                 theta,
      const SurfaceHeatLoss                       &loss,
      const double                                 dA,
      dealii::Vector<double>                      &residual,
      dealii::FullMatrix<double>                  *tangent);

    /**
     * The surface term on the straight edge @p x_a - @p x_b of a linear
     * triangle (TRI3) with the nodal temperatures @p theta_a, @p theta_b:
     * two-point Gauss on the edge in its present position, the spatial
     * form of the surface flux on B_n (5.45). Residual and tangent (if not
     * null) are overwritten; entry 0 belongs to a, 1 to b.
     */
    void
    surface_heat_loss_edge(const dealii::Point<2>     &x_a,
                           const dealii::Point<2>     &x_b,
                           const double                theta_a,
                           const double                theta_b,
                           const SurfaceHeatLoss      &loss,
                           dealii::Vector<double>     &residual,
                           dealii::FullMatrix<double> *tangent);

    /**
     * The surface term of (2.14), (2.18), (2.30) on one boundary face:
     *   r_C = -int N_C Q_sur(theta) dA
     * for the convection and radiation of @p loss, and its derivative. The
     * residual and the tangent (if not null) are overwritten.
     */
    template <int dim>
    void
    surface_heat_loss_face(const dealii::FEFaceValues<dim> &fe_face_values,
                           const std::vector<double>       &theta,
                           const SurfaceHeatLoss           &loss,
                           dealii::Vector<double>          &residual,
                           dealii::FullMatrix<double>      *tangent);
  } // namespace thermal
} // namespace surfin
