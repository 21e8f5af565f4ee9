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
        }
      result.pressure /= volume;
      result.J /= volume;
      result.von_mises /= volume;
      result.plastic_strain /= volume;
      return result;
    }
  } // namespace solid
} // namespace surfin
