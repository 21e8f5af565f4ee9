#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/materials/phase_mixture.h>
#include <surfin/solid/cell_geometry.h>

#include <vector>

namespace surfin
{
  namespace solid
  {
    /// History of a quadrature point of the thermo-mechanical element: the
    /// deformation gradient F_n of B_n with respect to B_0 (plane strain)
    /// and the isochoric viscous deformation C_mel,v^iso of the melt.
    struct ThermoMechanicalHistory
    {
      dealii::Tensor<2, 3> F_history = dealii::unit_symmetric_tensor<3>();
      dealii::SymmetricTensor<2, 3> viscous_deformation =
        dealii::unit_symmetric_tensor<3>();
    };

    /**
     * The history @p history re-referenced to its elastic state: the stress
     * of both phases depends on F and C_v only through b_e = F C_v^-1 F^T
     * and J = det F (the Kirchhoff stress of (5.20) is a function of them),
     * so F_n = b_e^(1/2) with C_v = I gives the same stress and the same
     * element residual of the momentum balance, while the flow rule (5.26)
     * changes only in its det C_v = 1 projection (an O(dt^2) term). In a
     * flowing melt F_n and C_v grow without bound and only their
     * combination is meaningful; interpolating them separately at a remesh
     * destroys it. What changes is the referential heat flux
     * Q = -k_0 grad_X theta (5.43): measured on the re-referenced
     * configuration it is -k_0 b_e / J grad_x theta in space, instead of
     * -k_0 F F^T / J grad_x theta with the accumulated F.
     */
    ThermoMechanicalHistory
    elastic_reference(const ThermoMechanicalHistory &history);

    /// What the thermo-mechanical element needs besides geometry and
    /// unknowns.
    struct ThermoMechanicalSettings
    {
      materials::PhaseMixtureParameters material;
      bool                              inertia = true;
      /// Whether the heat source of the transformation r_mec (5.37)-(5.38)
      /// enters the energy balance (the one-element example of figure 5.2
      /// leaves it out).
      bool transformation_heat = true;
      /// Body force per unit mass b (gravity).
      dealii::Tensor<1, 2> body_force;
      /// The u-phi-theta element (P1P1 of section 4.1.2 with the
      /// temperature): a nodal volume dilatation phi (component 3) sets the
      /// volume the law sees, F~ = (phi / J)^(1/3) F (4.4), so that the
      /// isochoric flow of the melt does not lock the linear triangle.
      bool mixed = false;
      /// alpha_s^phi / G of the projection stabilisation (4.7) (mixed only).
      double stabilisation_over_shear = 0.0;
      /// Factor of the phi equations (a bulk modulus, MPa), so that their
      /// residual is a force like that of the momentum balance.
      double phi_weight = 1.0;
    };

    /**
     * The monolithic u-theta element of the melt/solid mixture, TRI3 with
     * displacement and temperature at the corners, in the
     * updated-Lagrangian form (2.13)-(2.30) on B_n: with G_A = F_n^T
     * grad_{X_n} N_A and dV_0 = J_n^-1 dV_n,
     *   r^u_A = int [P G_A + rho_0 N_A (a - b)] dV_0,
     *   r^theta_C = int [N_C c_0 (theta - theta_n) / dt + G_C . k_0 grad_X
     *                    theta - N_C (r_mec + r_ext)] dV_0,
     * a the implicit Euler acceleration (2.22), P, c_0, k_0, r_mec of the
     * phase-mixture law (Algorithm 3) at F = F_n + sum_A d_A (x) G_A, and
     * the exact tangent (2.23)-(2.29) with the coupling blocks dP/dtheta
     * and dr_mec/dF. The unknowns d are the displacement from the mesh
     * configuration (components 0, 1 of the finite element) and the
     * temperature (component 2). The surface heat loss of the boundary
     * edges is a separate term (thermal::SurfaceHeatLoss).
     *
     * With ThermoMechanicalSettings::mixed, component 3 is the nodal volume
     * dilatation phi with respect to B_0 and the law sees
     * F~ = (phi / J)^(1/3) F (4.4); the phi equations are the stabilised
     * projection of J of (4.3), (4.7),
     *   r^phi_C = w int [N_C (phi - J) + s (N_C - 1/3) phi] dV_0,
     * with s = alpha_s^phi / G and the weight w; the history holds
     * F~ (4.5), and the tangent carries the chain rule through F~
     * (4.17)-(4.21) into dP/dF, dP/dphi, dr_mec/dF and dr_mec/dphi.
     */
    class ThermoMechanicalElement
    {
    public:
      explicit ThermoMechanicalElement(
        const ThermoMechanicalSettings &settings);

      /**
       * Residual and (if @p tangent is not null) tangent of the cell of
       * @p geometry in the part @p part, with the local dof values @p d
       * now, @p d_old at t_n and the velocity @p velocity at t_n, and the
       * external volumetric heat source @p external_heat_source (W/mm^3).
       * Throws StepFailure where J <= 0 or the law's local iteration
       * fails.
       */
      void
      assemble(
        const CellGeometry                                        &geometry,
        const std::vector<ThermoMechanicalHistory>::const_iterator history,
        const materials::PartState                                &part,
        const dealii::Vector<double>                              &d,
        const dealii::Vector<double>                              &d_old,
        const dealii::Vector<double>                              &velocity,
        const double                                               dt,
        const double                external_heat_source,
        dealii::Vector<double>     &residual,
        dealii::FullMatrix<double> *tangent) const;

      /// The history at the end of a converged step.
      void
      updated_history(
        const CellGeometry                                        &geometry,
        const std::vector<ThermoMechanicalHistory>::const_iterator history,
        const materials::PartState                                &part,
        const dealii::Vector<double>                              &d,
        const dealii::Vector<double>                              &d_old,
        const double                                               dt,
        std::vector<ThermoMechanicalHistory>::iterator updated) const;

      const materials::PhaseMixture &
      law() const
      {
        return material;
      }

    private:
      ThermoMechanicalSettings settings;
      materials::PhaseMixture  material;

      /// F, theta, theta_n and the referential gradients at point q.
      struct PointState
      {
        dealii::Tensor<2, 3> F;
        double               theta = 0.0, old_theta = 0.0;
        /// The nodal dilatation at q (mixed only) and J = det F.
        double phi = 1.0, J = 1.0;
        /// The stress-free volume ratio at theta and its derivative (mixed
        /// only: phi projects J / J_free).
        materials::StressFreeVolume       free_volume;
        dealii::Tensor<1, 2>              grad_theta;
        double                            dV0 = 0.0;
        std::vector<dealii::Tensor<1, 2>> G;
      };
      void
      point_state(const CellGeometry            &geometry,
                  const unsigned int             q,
                  const ThermoMechanicalHistory &history,
                  const materials::PartState    &part,
                  const dealii::Vector<double>  &d,
                  const dealii::Vector<double>  &d_old,
                  PointState                    &state) const;

      /// The deformation the law sees: F, or F~ of (4.4) (mixed).
      dealii::Tensor<2, 3>
      material_deformation(const PointState &state) const;
    };
  } // namespace solid
} // namespace surfin
