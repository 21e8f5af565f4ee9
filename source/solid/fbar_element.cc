#include <surfin/solid/fbar_element.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace surfin
{
  namespace solid
  {
    namespace
    {
      template <int dim>
      dealii::Tensor<2, dim>
      deformation_gradient(const std::vector<dealii::Tensor<2, dim>> &grad_phi,
                           const dealii::Vector<double>              &u_cell)
      {
        dealii::Tensor<2, dim> F = dealii::unit_symmetric_tensor<dim>();
        for (unsigned int i = 0; i < grad_phi.size(); ++i)
          F += u_cell[i] * grad_phi[i];
        return F;
      }

      template <int dim>
      dealii::Tensor<2, 3>
      embed(const dealii::Tensor<2, dim> &F)
      {
        dealii::Tensor<2, 3> F3 = dealii::unit_symmetric_tensor<3>();
        for (unsigned int a = 0; a < dim; ++a)
          for (unsigned int b = 0; b < dim; ++b)
            F3[a][b] = F[a][b];
        return F3;
      }

      /// What F_bar takes from the cell centre: F0^-1 and J0 = det F0.
      template <int dim>
      struct FBarCentre
      {
        dealii::Tensor<2, dim> F0_inv;
        double                 J0 = 1.0;

        FBarCentre(const FBarCellGradients<dim> &gradients,
                   const dealii::Vector<double> &u_cell)
        {
          const dealii::Tensor<2, dim> F0 =
            deformation_gradient(gradients.grad_phi_center, u_cell);
          J0 = determinant(F0);
          if (!(J0 > 0.0))
            throw std::domain_error("F-bar element: det F <= 0");
          F0_inv = invert(F0);
        }
      };

      /// The ingredients of F_bar at one quadrature point.
      template <int dim>
      struct FBarPoint
      {
        dealii::Tensor<2, dim> F, F_inv;
        double                 beta = 1.0;

        FBarPoint(const FBarCellGradients<dim> &gradients,
                  const dealii::Vector<double> &u_cell,
                  const FBarCentre<dim>        &centre,
                  const unsigned int            q)
        {
          F              = deformation_gradient(gradients.grad_phi[q], u_cell);
          const double J = determinant(F);
          if (!(J > 0.0))
            throw std::domain_error("F-bar element: det F <= 0");
          beta = dim == 2 ? std::sqrt(centre.J0 / J) : std::cbrt(centre.J0 / J);
          F_inv = invert(F);
        }

        dealii::Tensor<2, 3>
        F_bar() const
        {
          return embed<dim>(beta * F);
        }
      };
    } // namespace


    template <int dim>
    void
    FBarCellGradients<dim>::fill(const dealii::FEValues<dim> &values,
                                 const dealii::FEValues<dim> &center)
    {
      const auto        &fe     = values.get_fe();
      const unsigned int n_dofs = fe.n_dofs_per_cell();
      const unsigned int n_q    = values.n_quadrature_points;
      grad_phi.resize(n_q, std::vector<dealii::Tensor<2, dim>>(n_dofs));
      component.resize(n_dofs);
      grad_phi_center.resize(n_dofs);
      JxW.resize(n_q);
      for (unsigned int i = 0; i < n_dofs; ++i)
        {
          const unsigned int c = fe.system_to_component_index(i).first;
          component[i]         = c;
          for (unsigned int q = 0; q < n_q; ++q)
            {
              grad_phi[q][i]    = 0;
              grad_phi[q][i][c] = values.shape_grad_component(i, q, c);
            }
          grad_phi_center[i]    = 0;
          grad_phi_center[i][c] = center.shape_grad_component(i, 0, c);
        }
      for (unsigned int q = 0; q < n_q; ++q)
        JxW[q] = values.JxW(q);
    }


    template <int dim>
    FBarElement<dim>::FBarElement(const materials::SolidMaterial &material)
        : material(material)
    {
    }


    template <int dim>
    dealii::Tensor<2, 3>
    FBarElement<dim>::modified_deformation_gradient(
      const FBarCellGradients<dim> &gradients,
      const dealii::Vector<double> &u_cell,
      const unsigned int            q) const
    {
      return FBarPoint<dim>(gradients,
                            u_cell,
                            FBarCentre<dim>(gradients, u_cell),
                            q)
        .F_bar();
    }


    template <int dim>
    void
    FBarElement<dim>::cell_system(
      const FBarCellGradients<dim>               &gradients,
      const dealii::Vector<double>               &u_cell,
      const std::vector<materials::PlasticState> &old,
      std::vector<materials::PlasticState>       &updated,
      dealii::Vector<double>                     &residual,
      dealii::FullMatrix<double>                 *tangent) const
    {
      const unsigned int n_dofs = u_cell.size();
      const double       alpha  = 1.0 / dim;
      residual.reinit(n_dofs);
      if (tangent)
        tangent->reinit(n_dofs, n_dofs);
      updated.resize(old.size());

      // Fixed sizes on the stack (a Q1 cell has at most 24 dofs): this runs
      // for every cell in every assembly.
      constexpr unsigned int max_dofs = dim * (1u << dim);
      AssertThrow(n_dofs <= max_dofs,
                  dealii::ExcMessage("F-bar element: more dofs than Q1"));
      std::array<dealii::Tensor<2, dim>, max_dofs> dF_bar, A_dF_bar;
      std::array<double, max_dofs>                 g, P_G;
      std::array<double, max_dofs * max_dofs>      M, M0;
      const auto           &component = gradients.component;
      const FBarCentre<dim> centre(gradients, u_cell);
      // M0_ij (below) is the same at every quadrature point.
      if (tangent)
        for (unsigned int i = 0; i < n_dofs; ++i)
          for (unsigned int j = 0; j < n_dofs; ++j)
            {
              double m0 = 0.0;
              for (unsigned int b = 0; b < dim; ++b)
                m0 += centre.F0_inv[b][component[i]] *
                      gradients.grad_phi_center[j][component[j]][b];
              M0[i * n_dofs + j] = m0;
            }

      for (unsigned int q = 0; q < gradients.JxW.size(); ++q)
        {
          const FBarPoint<dim> point(gradients, u_cell, centre, q);
          dealii::Tensor<2, 3> P3;
          dealii::Tensor<4, 3> A3;
          material.stress(
            point.F_bar(), old[q], P3, tangent ? &A3 : nullptr, &updated[q]);

          dealii::Tensor<2, dim> P;
          for (unsigned int a = 0; a < dim; ++a)
            for (unsigned int b = 0; b < dim; ++b)
              P[a][b] = P3[a][b];
          const double P_F = scalar_product(P, point.F);
          const double JxW = gradients.JxW[q];

          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              const dealii::Tensor<2, dim> &G  = gradients.grad_phi[q][i];
              const dealii::Tensor<2, dim> &G0 = gradients.grad_phi_center[i];
              // g_i = alpha (F0^{-T} : G0_i - F^{-T} : G_i): d(ln beta)/du_i;
              // G_i = e_c (x) n_i, so F^{-T} : G_i = n_i . (column c of
              // F^-1).
              const unsigned int c       = component[i];
              double             trace_F = 0.0, trace_F0 = 0.0;
              for (unsigned int b = 0; b < dim; ++b)
                {
                  trace_F += point.F_inv[b][c] * G[c][b];
                  trace_F0 += centre.F0_inv[b][c] * G0[c][b];
                }
              g[i]      = alpha * (trace_F0 - trace_F);
              dF_bar[i] = point.beta * (G + point.F * g[i]);
              P_G[i]    = scalar_product(P, G);
              residual[i] += scalar_product(P, dF_bar[i]) * JxW;
            }
          if (!tangent)
            continue;

          for (unsigned int j = 0; j < n_dofs; ++j)
            {
              dealii::Tensor<2, dim> &AdF = A_dF_bar[j];
              AdF                         = 0;
              for (unsigned int a = 0; a < dim; ++a)
                for (unsigned int b = 0; b < dim; ++b)
                  for (unsigned int c = 0; c < dim; ++c)
                    for (unsigned int d = 0; d < dim; ++d)
                      AdF[a][b] += A3[a][b][c][d] * dF_bar[j][c][d];
            }
          // With G_i = e_c(i) (x) n_i (one component per dof),
          // F^-1 G_i = f_c(i) (x) n_i, f_c the column c of F^-1, so that
          // tr(F^-1 G_j F^-1 G_i) = (n_j . f_c(i)) (n_i . f_c(j)): the
          // products M_ij = n_j . f_c(i) (and M0_ij at the centre) give
          // d g_i / du_j = alpha (M_ij M_ji - M0_ij M0_ji).
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              const unsigned int ci = component[i];
              for (unsigned int j = 0; j < n_dofs; ++j)
                {
                  double m = 0.0;
                  for (unsigned int b = 0; b < dim; ++b)
                    m += point.F_inv[b][ci] *
                         gradients.grad_phi[q][j][component[j]][b];
                  M[i * n_dofs + j] = m;
                }
            }
          for (unsigned int i = 0; i < n_dofs; ++i)
            for (unsigned int j = 0; j < n_dofs; ++j)
              {
                const double dg_ij =
                  alpha * (M[i * n_dofs + j] * M[j * n_dofs + i] -
                           M0[i * n_dofs + j] * M0[j * n_dofs + i]);
                const double geometric =
                  point.beta *
                  (g[j] * (P_G[i] + P_F * g[i]) + g[i] * P_G[j] + P_F * dg_ij);
                (*tangent)(i, j) +=
                  (scalar_product(dF_bar[i], A_dF_bar[j]) + geometric) * JxW;
              }
        }
    }


    template struct FBarCellGradients<2>;
    template struct FBarCellGradients<3>;
    template class FBarElement<2>;
    template class FBarElement<3>;
  } // namespace solid
} // namespace surfin
