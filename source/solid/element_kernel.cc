#include <surfin/solid/element_kernel.h>

#include <cmath>

namespace surfin
{
  namespace solid
  {
    using dealii::Tensor;

    ElementType
    element_type_from_name(const std::string &name)
    {
      if (name == "TRI3")
        return ElementType::tri3;
      if (name == "TRI6")
        return ElementType::tri6;
      if (name == "P1P1")
        return ElementType::p1p1;
      throw std::invalid_argument("unknown element type " + name);
    }


    std::string
    element_type_name(const ElementType type)
    {
      switch (type)
        {
          case ElementType::tri3:
            return "TRI3";
          case ElementType::tri6:
            return "TRI6";
          default:
            return "P1P1";
        }
    }


    dealii::Quadrature<2>
    three_point_triangle_rule()
    {
      const std::vector<dealii::Point<2>> points = {
        dealii::Point<2>(1. / 6, 1. / 6),
        dealii::Point<2>(2. / 3, 1. / 6),
        dealii::Point<2>(1. / 6, 2. / 3)};
      return dealii::Quadrature<2>(points, std::vector<double>(3, 1. / 6));
    }


    ElementKernel::ElementKernel(const ElementSettings &settings)
        : settings_(settings)
    {
    }


    void
    ElementKernel::kinematics(const CellGeometry           &geometry,
                              const unsigned int            q,
                              const QuadratureHistory      &history,
                              const dealii::Vector<double> &d,
                              PointKinematics              &k) const
    {
      const auto        &fe = geometry.get_fe();
      const unsigned int n  = fe.n_dofs_per_cell();
      AssertIndexRange(n, max_dofs_per_cell + 1);

      const Tensor<2, 3> &F_n = history.F_history;
      k.dV0                   = geometry.JxW(q) / determinant(F_n);
      k.F                     = F_n;
      k.phi                   = 0.0;
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int c = fe.system_to_component_index(i).first;
          if (c < 2)
            {
              const Tensor<1, 2> &g = geometry.shape_grad(i, q);
              for (unsigned int L = 0; L < 2; ++L)
                k.G[i][L] = g[0] * F_n[0][L] + g[1] * F_n[1][L];
              for (unsigned int L = 0; L < 2; ++L)
                k.F[c][L] += d[i] * k.G[i][L];
            }
          else
            k.phi += d[i] * geometry.shape_value(i, q);
        }
      k.J = determinant(k.F);
      if (!(k.J > 0.0) || !std::isfinite(k.J))
        throw StepFailure("J = det F <= 0 at a quadrature point");
      if (settings_.type == ElementType::p1p1 &&
          (!(k.phi > 0.0) || !std::isfinite(k.phi)))
        throw StepFailure("volume dilatation phi <= 0 at a quadrature point");
    }


    Tensor<2, 3>
    ElementKernel::material_deformation(const PointKinematics &k) const
    {
      if (settings_.type == ElementType::p1p1)
        return std::cbrt(k.phi / k.J) * k.F;
      return k.F;
    }


    void
    ElementKernel::material_stress(const Tensor<2, 3>      &F,
                                   const QuadratureHistory &history,
                                   Tensor<2, 3>            &P,
                                   Tensor<4, 3>            *A,
                                   materials::PlasticState *updated) const
    {
      try
        {
          settings_.material.stress(F, history.plastic, P, A, updated);
        }
      catch (const materials::ReturnMappingFailure &failure)
        {
          throw StepFailure(failure.what());
        }
      catch (const std::domain_error &failure)
        {
          throw StepFailure(std::string("plastic return map: ") +
                            failure.what());
        }
    }


    void
    ElementKernel::assemble(
      const CellGeometry                                  &geometry,
      const std::vector<QuadratureHistory>::const_iterator history,
      const dealii::Vector<double>                        &d,
      const dealii::Vector<double>                        &d_old,
      const dealii::Vector<double>                        &velocity,
      const double                                         dt,
      dealii::Vector<double>                              &residual,
      dealii::FullMatrix<double>                          *tangent) const
    {
      const auto        &fe     = geometry.get_fe();
      const unsigned int n      = fe.n_dofs_per_cell();
      const bool         mixed  = settings_.type == ElementType::p1p1;
      const double       s      = settings_.stabilisation_over_shear;
      const double       rho    = settings_.density;
      const bool         moving = settings_.inertia;

      residual = 0;
      if (tangent)
        *tangent = 0;

      // The displacement dofs with their component, and the phi dofs.
      std::array<unsigned int, max_dofs_per_cell> u_dofs, component, phi_dofs;
      unsigned int                                n_u = 0, n_phi = 0;
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int c = fe.system_to_component_index(i).first;
          if (c < 2)
            {
              u_dofs[n_u]    = i;
              component[n_u] = c;
              ++n_u;
            }
          else
            phi_dofs[n_phi++] = i;
        }

      PointKinematics k;
      Tensor<2, 3>    P;
      Tensor<4, 3>    A_material;
      // Tangent with respect to F of the stress paired with grad delta u
      // (in-plane part), and for P1P1 its derivative with respect to phi.
      double A[2][2][2][2];
      double dP_dphi[2][2];

      for (unsigned int q = 0; q < geometry.n_quadrature_points; ++q)
        {
          kinematics(geometry, q, history[q], d, k);
          const Tensor<2, 3> F_inv_T = transpose(invert(k.F));

          if (!mixed)
            {
              material_stress(
                k.F, history[q], P, tangent ? &A_material : nullptr, nullptr);
              if (tangent)
                for (unsigned int i = 0; i < 2; ++i)
                  for (unsigned int J = 0; J < 2; ++J)
                    for (unsigned int kk = 0; kk < 2; ++kk)
                      for (unsigned int L = 0; L < 2; ++L)
                        A[i][J][kk][L] = A_material[i][J][kk][L];
            }
          else
            {
              // (4.4) and the chain rule (4.17), (4.18), (4.21).
              const double c = std::cbrt(k.phi / k.J);
              material_stress(c * k.F,
                              history[q],
                              P,
                              tangent ? &A_material : nullptr,
                              nullptr);
              if (tangent)
                for (unsigned int i = 0; i < 2; ++i)
                  for (unsigned int J = 0; J < 2; ++J)
                    {
                      // (A_material : F)_iJ, only in-plane iJ are needed.
                      double A_F = 0;
                      for (unsigned int m = 0; m < 3; ++m)
                        for (unsigned int N = 0; N < 3; ++N)
                          A_F += A_material[i][J][m][N] * k.F[m][N];
                      for (unsigned int kk = 0; kk < 2; ++kk)
                        for (unsigned int L = 0; L < 2; ++L)
                          A[i][J][kk][L] = c * (A_material[i][J][kk][L] -
                                                A_F * F_inv_T[kk][L] / 3.0);
                      dP_dphi[i][J] = c * A_F / (3.0 * k.phi);
                    }
            }

          // Acceleration of the implicit Euler scheme (2.22).
          Tensor<1, 2> acceleration;
          if (moving)
            for (unsigned int a = 0; a < n_u; ++a)
              {
                const unsigned int i = u_dofs[a];
                acceleration[component[a]] +=
                  geometry.shape_value(i, q) *
                  ((d[i] - d_old[i]) / dt - velocity[i]) / dt;
              }

          const double dV0 = k.dV0;
          for (unsigned int a = 0; a < n_u; ++a)
            {
              const unsigned int  i  = u_dofs[a];
              const unsigned int  ci = component[a];
              const Tensor<1, 2> &G  = k.G[i];
              double              r  = P[ci][0] * G[0] + P[ci][1] * G[1];
              if (rho != 0.0)
                r += rho * geometry.shape_value(i, q) *
                     (acceleration[ci] - settings_.body_force[ci]);
              residual[i] += r * dV0;
            }
          for (unsigned int a = 0; a < n_phi; ++a)
            {
              const unsigned int i   = phi_dofs[a];
              const double       N_i = geometry.shape_value(i, q);
              residual[i] +=
                (N_i * (k.phi - k.J) + s * (N_i - 1.0 / 3.0) * k.phi) * dV0;
            }
          if (!tangent)
            continue;

          for (unsigned int a = 0; a < n_u; ++a)
            {
              const unsigned int  i  = u_dofs[a];
              const unsigned int  ci = component[a];
              const Tensor<1, 2> &G  = k.G[i];
              // G_i . A[ci] for both components of the other dof.
              double GA[2][2];
              for (unsigned int kk = 0; kk < 2; ++kk)
                for (unsigned int L = 0; L < 2; ++L)
                  GA[kk][L] =
                    (G[0] * A[ci][0][kk][L] + G[1] * A[ci][1][kk][L]) * dV0;
              const double mass_i =
                moving ? rho * geometry.shape_value(i, q) / (dt * dt) * dV0
                       : 0.0;
              for (unsigned int b = 0; b < n_u; ++b)
                {
                  const unsigned int  j  = u_dofs[b];
                  const unsigned int  cj = component[b];
                  const Tensor<1, 2> &Gj = k.G[j];
                  double              K = GA[cj][0] * Gj[0] + GA[cj][1] * Gj[1];
                  if (moving && ci == cj)
                    K += mass_i * geometry.shape_value(j, q);
                  (*tangent)(i, j) += K;
                }
              if (mixed)
                {
                  const double dP_G =
                    (dP_dphi[ci][0] * G[0] + dP_dphi[ci][1] * G[1]) * dV0;
                  for (unsigned int b = 0; b < n_phi; ++b)
                    (*tangent)(i, phi_dofs[b]) +=
                      dP_G * geometry.shape_value(phi_dofs[b], q);
                }
            }
          for (unsigned int a = 0; a < n_phi; ++a)
            {
              const unsigned int i   = phi_dofs[a];
              const double       N_i = geometry.shape_value(i, q);
              const double       JN  = -N_i * k.J * dV0;
              for (unsigned int b = 0; b < n_u; ++b)
                {
                  const unsigned int  j  = u_dofs[b];
                  const unsigned int  cj = component[b];
                  const Tensor<1, 2> &Gj = k.G[j];
                  (*tangent)(i, j) +=
                    JN * (F_inv_T[cj][0] * Gj[0] + F_inv_T[cj][1] * Gj[1]);
                }
              const double stabilised = (N_i + s * (N_i - 1.0 / 3.0)) * dV0;
              for (unsigned int b = 0; b < n_phi; ++b)
                (*tangent)(i, phi_dofs[b]) +=
                  stabilised * geometry.shape_value(phi_dofs[b], q);
            }
        }
    }


    void
    ElementKernel::updated_history(
      const CellGeometry                                  &geometry,
      const std::vector<QuadratureHistory>::const_iterator history,
      const dealii::Vector<double>                        &d,
      std::vector<QuadratureHistory>::iterator             updated) const
    {
      PointKinematics k;
      for (unsigned int q = 0; q < geometry.n_quadrature_points; ++q)
        {
          kinematics(geometry, q, history[q], d, k);
          updated[q].F_history = material_deformation(k);
          // Only a material with history needs its return map here.
          if (settings_.material.has_history())
            {
              Tensor<2, 3> P;
              material_stress(updated[q].F_history,
                              history[q],
                              P,
                              nullptr,
                              &updated[q].plastic);
            }
          else
            updated[q].plastic = history[q].plastic;
        }
    }


    void
    ElementKernel::centre_stress(
      const std::array<dealii::Point<2>, 3>                       &X,
      const QuadratureHistory                                     &history,
      const std::array<Tensor<1, 2>, 3>                           &du,
      const std::array<double, 3>                                 &phi,
      dealii::SymmetricTensor<2, 2>                               &sigma,
      std::array<std::array<dealii::SymmetricTensor<2, 2>, 3>, 3> *d_sigma)
      const
    {
      // Gradients of the linear shape functions on B_n.
      const double area2 = (X[1][0] - X[0][0]) * (X[2][1] - X[0][1]) -
                           (X[2][0] - X[0][0]) * (X[1][1] - X[0][1]);
      std::array<Tensor<1, 2>, 3> grad_N;
      for (unsigned int a = 0; a < 3; ++a)
        {
          const dealii::Point<2> &p = X[(a + 1) % 3], &q = X[(a + 2) % 3];
          grad_N[a][0] = (p[1] - q[1]) / area2;
          grad_N[a][1] = (q[0] - p[0]) / area2;
        }

      // F = F_n + sum_a du_a (x) G_a with G_a = F_n^T grad N_a, as in
      // kinematics().
      const Tensor<2, 3>         &F_n = history.F_history;
      std::array<Tensor<1, 2>, 3> G;
      Tensor<2, 3>                F = F_n;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int L = 0; L < 2; ++L)
          {
            G[a][L] = grad_N[a][0] * F_n[0][L] + grad_N[a][1] * F_n[1][L];
            for (unsigned int c = 0; c < 2; ++c)
              F[c][L] += du[a][c] * G[a][L];
          }
      const double J = determinant(F);
      if (!(J > 0.0) || !std::isfinite(J))
        throw StepFailure("J = det F <= 0 at a contact element's base");
      const bool   mixed    = settings_.type == ElementType::p1p1;
      const double phi_mean = (phi[0] + phi[1] + phi[2]) / 3.0;
      if (mixed && !(phi_mean > 0.0))
        throw StepFailure("phi <= 0 at a contact element's base");
      const double       scale = mixed ? std::cbrt(phi_mean / J) : 1.0;
      const Tensor<2, 3> F_m   = scale * F;

      Tensor<2, 3> P;
      Tensor<4, 3> A;
      material_stress(F_m, history, P, d_sigma ? &A : nullptr, nullptr);
      const double       J_m     = determinant(F_m);
      const Tensor<2, 3> sigma_3 = P * transpose(F_m) / J_m;
      for (unsigned int i = 0; i < 2; ++i)
        for (unsigned int j = i; j < 2; ++j)
          sigma[i][j] = sigma_3[i][j];
      if (!d_sigma)
        return;

      // d sigma = (A : dF_m F_m^T + P dF_m^T) / J_m - sigma (F_m^-T : dF_m).
      const Tensor<2, 3> F_inv_T    = transpose(invert(F));
      const Tensor<2, 3> F_m_inv_T  = transpose(invert(F_m));
      const auto         d_sigma_of = [&](const Tensor<2, 3> &dF_m) {
        const Tensor<2, 3> dP = dealii::double_contract<2, 0, 3, 1>(A, dF_m);
        const Tensor<2, 3> d_sigma3 =
          (dP * transpose(F_m) + P * transpose(dF_m)) / J_m -
          sigma_3 * scalar_product(F_m_inv_T, dF_m);
        dealii::SymmetricTensor<2, 2> result;
        for (unsigned int i = 0; i < 2; ++i)
          for (unsigned int j = i; j < 2; ++j)
            result[i][j] = d_sigma3[i][j];
        return result;
      };
      for (unsigned int a = 0; a < 3; ++a)
        {
          for (unsigned int c = 0; c < 2; ++c)
            {
              Tensor<2, 3> dF;
              for (unsigned int L = 0; L < 2; ++L)
                dF[c][L] = G[a][L];
              // (4.4): F~ = (phi / J)^(1/3) F.
              const Tensor<2, 3> dF_m =
                mixed ? Tensor<2, 3>(scale * dF -
                                     F_m * scalar_product(F_inv_T, dF) / 3.0)
                      : dF;
              (*d_sigma)[a][c] = d_sigma_of(dF_m);
            }
          (*d_sigma)[a][2] = mixed ? d_sigma_of(F_m / (9.0 * phi_mean))
                                   : dealii::SymmetricTensor<2, 2>();
        }
    }


    CellResults
    ElementKernel::cell_results(
      const CellGeometry                                  &geometry,
      const std::vector<QuadratureHistory>::const_iterator history,
      const dealii::Vector<double>                        &d) const
    {
      PointKinematics k;
      CellResults     result;
      double          volume = 0.0;
      for (unsigned int q = 0; q < geometry.n_quadrature_points; ++q)
        {
          kinematics(geometry, q, history[q], d, k);
          // The stored history as it is: output shows the accepted state
          // and cannot fail on a return map.
          const Tensor<2, 3> F_stress = material_deformation(k);
          const Tensor<2, 3> P =
            settings_.material.piola_stress(F_stress, history[q].plastic);
          const Tensor<2, 3> sigma =
            P * transpose(F_stress) / determinant(F_stress);
          const double mean = trace(sigma) / 3.0;
          Tensor<2, 3> dev  = sigma;
          for (unsigned int i = 0; i < 3; ++i)
            dev[i][i] -= mean;
          const double dV = k.J * k.dV0;
          volume += dV;
          result.pressure += -mean * dV;
          result.J += k.J * dV;
          result.von_mises += std::sqrt(1.5 * scalar_product(dev, dev)) * dV;
          result.plastic_strain += history[q].plastic.eps_p * dV;
          result.deviatoric_mandel +=
            determinant(F_stress) * std::sqrt(scalar_product(dev, dev)) * dV;
        }
      result.pressure /= volume;
      result.J /= volume;
      result.von_mises /= volume;
      result.plastic_strain /= volume;
      result.deviatoric_mandel /= volume;
      return result;
    }
  } // namespace solid
} // namespace surfin
