#include <surfin/thermal/heat_balance.h>

#include <array>
#include <cmath>

namespace surfin
{
  namespace thermal
  {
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
      const materials::CaloricResponse                      &m,
      const double                                           dV,
      dealii::Vector<double>                                &residual,
      dealii::FullMatrix<double>                            *tangent)
    {
      const double rate = (theta - old_theta) / time_step;
      // Everything that multiplies N_C, and its theta-derivative.
      const double source            = m.heat_capacity * rate - m.heat_source;
      const double source_derivative = m.heat_capacity_derivative * rate +
                                       m.heat_capacity / time_step -
                                       m.heat_source_derivative;
      for (unsigned int a = 0; a < dofs.size(); ++a)
        {
          const double G_grad = G[a] * grad_theta;
          residual[dofs[a]] +=
            (N[a] * source + m.heat_conductivity * G_grad) * dV;
          if (tangent)
            for (unsigned int b = 0; b < dofs.size(); ++b)
              (*tangent)(dofs[a], dofs[b]) +=
                (N[a] * source_derivative * N[b] +
                 m.heat_conductivity * (G[a] * G[b]) +
                 m.heat_conductivity_derivative * G_grad * N[b]) *
                dV;
        }
    }


    template <int dim>
    void
    heat_balance_cell(const dealii::FEValues<dim> &fe_values,
                      const std::vector<double>   &theta,
                      const std::vector<double>   &old_theta,
                      const double                 time_step,
                      const HeatBalanceMaterial   &material,
                      dealii::Vector<double>      &residual,
                      dealii::FullMatrix<double>  *tangent)
    {
      const unsigned int n = fe_values.dofs_per_cell;
      residual.reinit(n);
      if (tangent)
        tangent->reinit(n, n);
      std::vector<unsigned int>           dofs(n);
      std::vector<double>                 N(n);
      std::vector<dealii::Tensor<1, dim>> G(n);
      for (unsigned int i = 0; i < n; ++i)
        dofs[i] = i;
      for (const unsigned int q : fe_values.quadrature_point_indices())
        {
          double                 theta_q = 0.0, old_q = 0.0;
          dealii::Tensor<1, dim> grad;
          for (unsigned int i = 0; i < n; ++i)
            {
              N[i] = fe_values.shape_value(i, q);
              G[i] = fe_values.shape_grad(i, q);
              theta_q += theta[i] * N[i];
              old_q += old_theta[i] * N[i];
              grad += theta[i] * G[i];
            }
          add_heat_balance_point<dim>(dofs,
                                      N,
                                      G,
                                      theta_q,
                                      old_q,
                                      grad,
                                      time_step,
                                      material(q, theta_q, old_q, time_step),
                                      fe_values.JxW(q),
                                      residual,
                                      tangent);
        }
    }


    void
    add_surface_heat_loss_point(
      const dealii::ArrayView<const unsigned int> &dofs,
      const dealii::ArrayView<const double>       &N,
      const double                                 theta,
      const SurfaceHeatLoss                       &loss,
      const double                                 dA,
      dealii::Vector<double>                      &residual,
      dealii::FullMatrix<double>                  *tangent)
    {
      const double flux       = loss.flux(theta);
      const double derivative = loss.flux_derivative(theta);
      for (unsigned int a = 0; a < dofs.size(); ++a)
        {
          residual[dofs[a]] -= N[a] * flux * dA;
          if (tangent)
            for (unsigned int b = 0; b < dofs.size(); ++b)
              (*tangent)(dofs[a], dofs[b]) -= N[a] * derivative * N[b] * dA;
        }
    }


    void
    surface_heat_loss_edge(const dealii::Point<2>     &x_a,
                           const dealii::Point<2>     &x_b,
                           const double                theta_a,
                           const double                theta_b,
                           const SurfaceHeatLoss      &loss,
                           dealii::Vector<double>     &residual,
                           dealii::FullMatrix<double> *tangent)
    {
      residual.reinit(2);
      if (tangent)
        tangent->reinit(2, 2);
      const double                      length = x_a.distance(x_b);
      const std::array<unsigned int, 2> dofs   = {{0, 1}};
      for (const double s :
           {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)})
        {
          const std::array<double, 2> N = {{1.0 - s, s}};
          add_surface_heat_loss_point(dofs,
                                      N,
                                      N[0] * theta_a + N[1] * theta_b,
                                      loss,
                                      0.5 * length,
                                      residual,
                                      tangent);
        }
    }


    template <int dim>
    void
    surface_heat_loss_face(const dealii::FEFaceValues<dim> &fe_face_values,
                           const std::vector<double>       &theta,
                           const SurfaceHeatLoss           &loss,
                           dealii::Vector<double>          &residual,
                           dealii::FullMatrix<double>      *tangent)
    {
      const unsigned int n = fe_face_values.dofs_per_cell;
      residual.reinit(n);
      if (tangent)
        tangent->reinit(n, n);
      std::vector<unsigned int> dofs(n);
      std::vector<double>       N(n);
      for (unsigned int i = 0; i < n; ++i)
        dofs[i] = i;
      for (const unsigned int q : fe_face_values.quadrature_point_indices())
        {
          double theta_q = 0.0;
          for (unsigned int i = 0; i < n; ++i)
            {
              N[i] = fe_face_values.shape_value(i, q);
              theta_q += theta[i] * N[i];
            }
          add_surface_heat_loss_point(
            dofs, N, theta_q, loss, fe_face_values.JxW(q), residual, tangent);
        }
    }


    template void
    add_heat_balance_point<2>(
      const dealii::ArrayView<const unsigned int> &,
      const dealii::ArrayView<const double> &,
      const dealii::ArrayView<const dealii::Tensor<1, 2>> &,
      const double,
      const double,
      const dealii::Tensor<1, 2> &,
      const double,
      const materials::CaloricResponse &,
      const double,
      dealii::Vector<double> &,
      dealii::FullMatrix<double> *);
    template void
    add_heat_balance_point<3>(
      const dealii::ArrayView<const unsigned int> &,
      const dealii::ArrayView<const double> &,
      const dealii::ArrayView<const dealii::Tensor<1, 3>> &,
      const double,
      const double,
      const dealii::Tensor<1, 3> &,
      const double,
      const materials::CaloricResponse &,
      const double,
      dealii::Vector<double> &,
      dealii::FullMatrix<double> *);
    template void
    heat_balance_cell<2>(const dealii::FEValues<2> &,
                         const std::vector<double> &,
                         const std::vector<double> &,
                         const double,
                         const HeatBalanceMaterial &,
                         dealii::Vector<double> &,
                         dealii::FullMatrix<double> *);
    template void
    heat_balance_cell<3>(const dealii::FEValues<3> &,
                         const std::vector<double> &,
                         const std::vector<double> &,
                         const double,
                         const HeatBalanceMaterial &,
                         dealii::Vector<double> &,
                         dealii::FullMatrix<double> *);
    template void
    surface_heat_loss_face<2>(const dealii::FEFaceValues<2> &,
                              const std::vector<double> &,
                              const SurfaceHeatLoss &,
                              dealii::Vector<double> &,
                              dealii::FullMatrix<double> *);
    template void
    surface_heat_loss_face<3>(const dealii::FEFaceValues<3> &,
                              const std::vector<double> &,
                              const SurfaceHeatLoss &,
                              dealii::Vector<double> &,
                              dealii::FullMatrix<double> *);
  } // namespace thermal
} // namespace surfin
