#include <deal.II/base/symmetric_tensor.h>

#include <surfin/solid/element_kernel.h>
#include <surfin/solid/thermo_mechanical_element.h>
#include <surfin/thermal/heat_balance.h>

#include <cmath>
#include <stdexcept>

namespace surfin
{
  namespace solid
  {
    using dealii::Tensor;

    ThermoMechanicalHistory
    elastic_reference(const ThermoMechanicalHistory &history)
    {
      const Tensor<2, 3>                 &F   = history.F_history;
      const dealii::SymmetricTensor<2, 3> b_e = dealii::symmetrize(
        F * invert(Tensor<2, 3>(history.viscous_deformation)) * transpose(F));
      ThermoMechanicalHistory reference;
      reference.F_history = 0;
      for (const auto &[value, vector] : dealii::eigenvectors(b_e))
        reference.F_history += std::sqrt(value) * outer_product(vector, vector);
      return reference;
    }


    ThermoMechanicalElement::ThermoMechanicalElement(
      const ThermoMechanicalSettings &settings)
        : settings(settings)
        , material(settings.material)
    {
    }


    void
    ThermoMechanicalElement::point_state(const CellGeometry &geometry,
                                         const unsigned int  q,
                                         const ThermoMechanicalHistory &history,
                                         const materials::PartState    &part,
                                         const dealii::Vector<double>  &d,
                                         const dealii::Vector<double>  &d_old,
                                         PointState &state) const
    {
      const auto        &fe  = geometry.get_fe();
      const unsigned int n   = fe.n_dofs_per_cell();
      const auto        &F_n = history.F_history;
      state.dV0              = geometry.JxW(q) / determinant(F_n);
      state.F                = F_n;
      state.theta            = 0.0;
      state.old_theta        = 0.0;
      state.grad_theta       = 0;
      state.phi              = settings.mixed ? 0.0 : 1.0;
      state.G.resize(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const Tensor<1, 2> &g = geometry.shape_grad(i, q);
          for (unsigned int L = 0; L < 2; ++L)
            state.G[i][L] = g[0] * F_n[0][L] + g[1] * F_n[1][L];
          const unsigned int c = fe.system_to_component_index(i).first;
          if (c < 2)
            for (unsigned int L = 0; L < 2; ++L)
              state.F[c][L] += d[i] * state.G[i][L];
          else if (c == 2)
            {
              state.theta += d[i] * geometry.shape_value(i, q);
              state.old_theta += d_old[i] * geometry.shape_value(i, q);
              state.grad_theta += d[i] * state.G[i];
            }
          else
            state.phi += d[i] * geometry.shape_value(i, q);
        }
      state.J = determinant(state.F);
      if (!(state.J > 0.0) || !std::isfinite(state.J))
        throw StepFailure("J = det F <= 0 at a quadrature point");
      if (!(state.phi > 0.0) || !std::isfinite(state.phi))
        throw StepFailure("volume dilatation phi <= 0 at a quadrature point");
      if (settings.mixed)
        state.free_volume = material.stress_free_volume(state.theta, part);
    }


    Tensor<2, 3>
    ThermoMechanicalElement::material_deformation(const PointState &state) const
    {
      if (settings.mixed)
        return std::cbrt(state.phi * state.free_volume.ratio / state.J) *
               state.F;
      return state.F;
    }


    void
    ThermoMechanicalElement::assemble(
      const CellGeometry                                        &geometry,
      const std::vector<ThermoMechanicalHistory>::const_iterator history,
      const materials::PartState                                &part,
      const dealii::Vector<double>                              &d,
      const dealii::Vector<double>                              &d_old,
      const dealii::Vector<double>                              &velocity,
      const double                                               dt,
      const double                external_heat_source,
      dealii::Vector<double>     &residual,
      dealii::FullMatrix<double> *tangent) const
    {
      const auto        &fe = geometry.get_fe();
      const unsigned int n  = fe.n_dofs_per_cell();
      residual              = 0;
      if (tangent)
        *tangent = 0;

      std::vector<unsigned int> u_dofs, theta_dofs, phi_dofs;
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int c = fe.system_to_component_index(i).first;
          (c < 2 ? u_dofs : c == 2 ? theta_dofs : phi_dofs).push_back(i);
        }
      std::vector<double>       N_theta(theta_dofs.size());
      std::vector<Tensor<1, 2>> G_theta(theta_dofs.size());

      PointState state;
      for (unsigned int q = 0; q < geometry.n_quadrature_points; ++q)
        {
          point_state(geometry, q, history[q], part, d, d_old, state);
          materials::PhaseMixtureResponse m;
          try
            {
              m = material.evaluate(material_deformation(state),
                                    state.theta,
                                    state.old_theta,
                                    history[q].viscous_deformation,
                                    dt,
                                    part);
            }
          catch (const std::runtime_error &failure)
            {
              throw StepFailure(failure.what());
            }
          const double dV0 = state.dV0;
          // F^-T enters only the phi terms.
          const Tensor<2, 3> F_inv_T =
            settings.mixed ? transpose(invert(state.F)) : Tensor<2, 3>();
          // Derivatives in phi of P and r_mec (mixed only); dP/dF and
          // d r_mec / dF become those in F through F~ (4.17)-(4.21).
          Tensor<2, 3> dP_dphi;
          double       dr_dphi = 0.0;
          // J_free' / J_free: F~ grows with J_free^(1/3) at fixed phi and F.
          const double free_volume_rate =
            state.free_volume.temperature_derivative / state.free_volume.ratio;
          if (settings.mixed && tangent)
            {
              const double c =
                std::cbrt(state.phi * state.free_volume.ratio / state.J);
              auto        &A = m.piola_stress_derivative;
              Tensor<2, 3> A_F;
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int J = 0; J < 3; ++J)
                  A_F[i][J] = scalar_product(A[i][J], state.F);
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int J = 0; J < 3; ++J)
                  A[i][J] = c * (A[i][J] - A_F[i][J] * F_inv_T / 3.0);
              dP_dphi          = c * A_F / (3.0 * state.phi);
              auto        &R   = m.heat_source_deformation_derivative;
              const double R_F = scalar_product(R, state.F);
              R                = c * (R - R_F * F_inv_T / 3.0);
              dr_dphi          = c * R_F / (3.0 * state.phi);
              // d/dtheta through F~ = dP/dphi phi J_free' / J_free.
              m.piola_stress_temperature_derivative +=
                state.phi * free_volume_rate * dP_dphi;
              m.thermal.heat_source_derivative +=
                state.phi * free_volume_rate * dr_dphi;
            }

          // Momentum: stress, inertia (2.22) and body force.
          Tensor<1, 2> acceleration;
          if (settings.inertia)
            for (const unsigned int i : u_dofs)
              acceleration[fe.system_to_component_index(i).first] +=
                geometry.shape_value(i, q) *
                ((d[i] - d_old[i]) / dt - velocity[i]) / dt;
          const double rho = m.density;
          for (const unsigned int i : u_dofs)
            {
              const unsigned int  c = fe.system_to_component_index(i).first;
              const Tensor<1, 2> &G = state.G[i];
              residual[i] +=
                (m.piola_stress[c][0] * G[0] + m.piola_stress[c][1] * G[1] +
                 rho * geometry.shape_value(i, q) *
                   (acceleration[c] - settings.body_force[c])) *
                dV0;
            }

          // Energy, with the external source added to the law's.
          materials::CaloricResponse caloric = m.thermal;
          if (!settings.transformation_heat)
            {
              caloric.heat_source            = 0.0;
              caloric.heat_source_derivative = 0.0;
            }
          caloric.heat_source += external_heat_source;
          for (unsigned int a = 0; a < theta_dofs.size(); ++a)
            {
              N_theta[a] = geometry.shape_value(theta_dofs[a], q);
              G_theta[a] = state.G[theta_dofs[a]];
            }
          thermal::add_heat_balance_point<2>(theta_dofs,
                                             N_theta,
                                             G_theta,
                                             state.theta,
                                             state.old_theta,
                                             state.grad_theta,
                                             dt,
                                             caloric,
                                             dV0,
                                             residual,
                                             tangent);
          // The stabilised projection (4.3), (4.7) of the elastic volume
          // J / J_free onto phi: a continuous phi then represents the jump
          // of the stress-free volume between solid plate, solid stream and
          // melt without a volumetric stress.
          const double w     = settings.phi_weight,
                       s_phi = settings.stabilisation_over_shear;
          const double J_elastic =
            settings.mixed ? state.J / state.free_volume.ratio : 0.0;
          for (const unsigned int i : phi_dofs)
            {
              const double N_i = geometry.shape_value(i, q);
              residual[i] += w *
                             (N_i * (state.phi - J_elastic) +
                              s_phi * (N_i - 1.0 / 3.0) * state.phi) *
                             dV0;
            }
          if (!tangent)
            continue;

          for (const unsigned int i : phi_dofs)
            {
              const double N_i = geometry.shape_value(i, q);
              for (const unsigned int j : u_dofs)
                {
                  const unsigned int  k = fe.system_to_component_index(j).first;
                  const Tensor<1, 2> &Gj = state.G[j];
                  (*tangent)(i, j) -=
                    w * N_i * J_elastic *
                    (F_inv_T[k][0] * Gj[0] + F_inv_T[k][1] * Gj[1]) * dV0;
                }
              for (unsigned int b = 0; b < theta_dofs.size(); ++b)
                (*tangent)(i, theta_dofs[b]) +=
                  w * N_i * J_elastic * free_volume_rate * N_theta[b] * dV0;
              for (const unsigned int j : phi_dofs)
                (*tangent)(i, j) += w * (N_i + s_phi * (N_i - 1.0 / 3.0)) *
                                    geometry.shape_value(j, q) * dV0;
            }

          for (const unsigned int i : u_dofs)
            {
              const unsigned int  c  = fe.system_to_component_index(i).first;
              const Tensor<1, 2> &Gi = state.G[i];
              const double        Ni = geometry.shape_value(i, q);
              for (const unsigned int j : u_dofs)
                {
                  // K^uu (2.24) and the mass of (2.23).
                  const unsigned int  k = fe.system_to_component_index(j).first;
                  const Tensor<1, 2> &Gj = state.G[j];
                  double              K  = 0.0;
                  for (unsigned int J = 0; J < 2; ++J)
                    for (unsigned int L = 0; L < 2; ++L)
                      K +=
                        Gi[J] * m.piola_stress_derivative[c][J][k][L] * Gj[L];
                  if (settings.inertia && c == k)
                    K += rho * Ni * geometry.shape_value(j, q) / (dt * dt);
                  (*tangent)(i, j) += K * dV0;
                }
              // K^u theta (2.25).
              for (unsigned int b = 0; b < theta_dofs.size(); ++b)
                (*tangent)(i, theta_dofs[b]) +=
                  (Gi[0] * m.piola_stress_temperature_derivative[c][0] +
                   Gi[1] * m.piola_stress_temperature_derivative[c][1]) *
                  N_theta[b] * dV0;
              for (const unsigned int j : phi_dofs)
                (*tangent)(i, j) +=
                  (Gi[0] * dP_dphi[c][0] + Gi[1] * dP_dphi[c][1]) *
                  geometry.shape_value(j, q) * dV0;
            }
          // K^theta u (2.26): only the heat source depends on F.
          if (settings.transformation_heat)
            for (unsigned int a = 0; a < theta_dofs.size(); ++a)
              for (const unsigned int j : u_dofs)
                {
                  const unsigned int  k = fe.system_to_component_index(j).first;
                  const Tensor<1, 2> &Gj = state.G[j];
                  (*tangent)(theta_dofs[a], j) -=
                    N_theta[a] *
                    (m.heat_source_deformation_derivative[k][0] * Gj[0] +
                     m.heat_source_deformation_derivative[k][1] * Gj[1]) *
                    dV0;
                }
          if (settings.transformation_heat)
            for (unsigned int a = 0; a < theta_dofs.size(); ++a)
              for (const unsigned int j : phi_dofs)
                (*tangent)(theta_dofs[a], j) -=
                  N_theta[a] * dr_dphi * geometry.shape_value(j, q) * dV0;
        }
    }


    void
    ThermoMechanicalElement::updated_history(
      const CellGeometry                                        &geometry,
      const std::vector<ThermoMechanicalHistory>::const_iterator history,
      const materials::PartState                                &part,
      const dealii::Vector<double>                              &d,
      const dealii::Vector<double>                              &d_old,
      const double                                               dt,
      std::vector<ThermoMechanicalHistory>::iterator             updated) const
    {
      PointState state;
      for (unsigned int q = 0; q < geometry.n_quadrature_points; ++q)
        {
          point_state(geometry, q, history[q], part, d, d_old, state);
          const Tensor<2, 3> F           = material_deformation(state);
          const auto         m           = material.evaluate(F,
                                           state.theta,
                                           state.old_theta,
                                           history[q].viscous_deformation,
                                           dt,
                                           part);
          updated[q].F_history           = F;
          updated[q].viscous_deformation = m.viscous_deformation;
        }
    }
  } // namespace solid
} // namespace surfin
