#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace surfin
{
  namespace materials
  {
    /// The coefficients of the melt/solid law, Table 5.1 (units g-mm-ms:
    /// MPa, mJ, W, degrees Celsius).
    struct PhaseMixtureParameters
    {
      struct Melt
      {
        double density                = 6.8e-3;
        double young_modulus          = 2.0e3;
        double poisson_ratio          = 0.26;
        double viscosity              = 800e-6;
        double specific_heat_capacity = 830.0;
        double heat_conductivity      = 30.5e-3;
      };
      struct Solid
      {
        double density = 7.8e-3;
        /// E_sol(theta) = E_0 + slope (theta - theta_E), (5.51).
        double young_modulus                       = 195e3;
        double young_modulus_slope                 = -81.66;
        double young_modulus_reference_temperature = 24.0;
        double poisson_ratio                       = 0.26;
        double thermal_expansion                   = 1.4e-5;
        double specific_heat_capacity              = 750.0;
        double specific_latent_heat                = 260e3;
        double heat_conductivity                   = 23.4e-3;
      };
      /// How the transformation rate of the heat source is discretised in
      /// time: the tangent d zeta / d theta (theta - theta_n) / dt of
      /// Algorithm 3, line 10, or the difference quotient (zeta(theta) -
      /// zeta(theta_n)) / dt, which releases the latent heat of every step
      /// exactly however far the step jumps across the melt range.
      enum class TransformationRate
      {
        tangent,
        difference_quotient
      };

      Melt  melt;
      Solid solid;
      /// The volumetric transformation stretch of melting, rho_0sld /
      /// rho_0lqd of (5.15) with the densities at the solidus and liquidus
      /// temperatures (Table 5.2: 1.058; the phase densities of Table 5.1
      /// are representative values over each phase's range and contain
      /// thermal expansion).
      double             transformation_stretch = 1.058;
      double             melt_temperature       = 1400.0;
      double             melt_range             = 50.0;
      double             absolute_zero          = -273.15;
      TransformationRate transformation_rate =
        TransformationRate::difference_quotient;

      /// Declares the entries and the subsections "melt" and "solid" in the
      /// current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads them; an InputError for a non-positive density, modulus,
      /// viscosity, heat capacity, conductivity or melt range, and for a
      /// Poisson ratio outside (-1, 0.5).
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// The phase a part of the body starts in (Algorithm 3, lines 4-8): the
    /// baseplate is solid, the stream (and the connection zone) molten. It
    /// decides which phase carries the transformation stretch and where the
    /// solid's thermal expansion is measured from.
    struct PartState
    {
      enum class InitialPhase
      {
        solid,
        melt
      };
      InitialPhase initial_phase       = InitialPhase::solid;
      double       initial_temperature = 25.0;
    };

    /// The thermal quantities of a point with their theta-derivatives:
    /// melt mass fraction zeta_mel (5.10), averaged heat capacity c_0 (per
    /// reference volume, (5.9)) and conductivity k_0 (5.44) (the heat flux
    /// is Q = -k_0 grad_X theta, (5.43)), and the heat source of the phase
    /// transformation per reference volume, r_mec = D - theta dD/dtheta of
    /// (5.37)-(5.38).
    struct CaloricResponse
    {
      double melt_fraction = 0.0;
      double heat_capacity = 0.0, heat_capacity_derivative = 0.0;
      double heat_conductivity = 0.0, heat_conductivity_derivative = 0.0;
      double heat_source = 0.0, heat_source_derivative = 0.0;
    };

    /// The response of the law at one point, with its exact derivatives in
    /// the deformation gradient F and the temperature theta.
    struct PhaseMixtureResponse
    {
      /// The thermal quantities; the heat source includes the mechanical
      /// energies.
      CaloricResponse thermal;
      /// The volume fractions xi_sol, xi_mel of Algorithm 3, line 27.
      double solid_volume_fraction = 0.0, melt_volume_fraction = 0.0;
      /// The part's referential mass density rho_0.
      double density = 0.0;
      /// Piola stress P, dP/dF (A_iJkL = dP_iJ / dF_kL) and dP/dtheta.
      dealii::Tensor<2, 3> piola_stress;
      dealii::Tensor<4, 3> piola_stress_derivative;
      dealii::Tensor<2, 3> piola_stress_temperature_derivative;
      /// d r_mec / dF.
      dealii::Tensor<2, 3> heat_source_deformation_derivative;
      /// The isochoric viscous deformation C_mel,v^iso at the end of the
      /// step (the history variable).
      dealii::SymmetricTensor<2, 3> viscous_deformation;
    };

    /// A stress-free volume ratio and its derivative in the temperature
    /// (PhaseMixture::stress_free_volume()).
    struct StressFreeVolume
    {
      double ratio                  = 1.0;
      double temperature_derivative = 0.0;
    };

    /**
     * The thermo-mechanical phase-transformation law of melt and solid,
     * thesis 5.1 and Algorithm 3: a purely temperature-driven melt fraction
     * (5.10), Voigt homogenisation F = F_mel = F_sol (5.7) of two
     * hyperelastic phases (5.18), (5.31) weighted by their volume
     * fractions (5.8); the melt is a Maxwell fluid whose isochoric viscous
     * deformation C_v evolves by (5.26) under the constraint det C_v = 1
     * (local Newton of (5.28)-(5.30)), the solid inherits C_v of the last
     * step (5.32); volumetric transformation stretches (5.15) and thermal
     * expansion (5.17); E_sol(theta) of (5.51); latent heat and mechanical
     * heat source (5.37)-(5.38); averaged heat capacity and conductivity.
     *
     * Two choices that the thesis leaves open are made here:
     * - E_sol(theta) of (5.51) is held at its value at the melt temperature
     *   above it (it would turn negative above 2412 C, where the stream
     *   starts; the solid fraction is below one half there).
     * - The caloric energies (5.33)-(5.34) take the absolute temperature
     *   theta - absolute_zero, so that r_mec of (5.38) contains, besides
     *   the latent heat L, the term (c_mel - c_sol)(theta - absolute_zero):
     *   the difference of the phases' internal energies c theta.
     * The thermoelastic heat source (5.35), the viscous dissipation and the
     * term chi of (5.42) are neglected, as in the thesis.
     *
     * The derivatives are exact: forward-mode automatic differentiation in
     * F and theta through the whole law, with the converged local problem
     * differentiated by the implicit function theorem (one Newton step in
     * the differentiated numbers from the converged state). The law works on
     * 3x3 deformation gradients (plane strain passes F_33 = 1) and knows
     * nothing of meshes.
     */
    class PhaseMixture
    {
    public:
      explicit PhaseMixture(const PhaseMixtureParameters &parameters);

      /**
       * The response at @p F and @p theta after a time step @p time_step
       * from the temperature @p old_temperature and the viscous deformation
       * @p old_viscous_deformation, for a point of the part @p part. Throws
       * std::runtime_error if the viscous local Newton iteration fails.
       */
      PhaseMixtureResponse
      evaluate(const dealii::Tensor<2, 3>          &F,
               const double                         theta,
               const double                         old_temperature,
               const dealii::SymmetricTensor<2, 3> &old_viscous_deformation,
               const double                         time_step,
               const PartState                     &part) const;

      /**
       * The thermal part of evaluate() alone: heat capacity, conductivity
       * and the heat source of the transformation without the mechanical
       * energies (the model of a heat-conduction problem with phase change
       * in a body at rest, e.g. the Stefan problem, where deformation
       * cannot matter).
       */
      CaloricResponse
      caloric_response(const double     theta,
                       const double     old_temperature,
                       const double     time_step,
                       const PartState &part) const;

      /**
       * The volume ratio J at which a point of @p part at @p theta carries
       * no volumetric stress (F = J^(1/3) I, C_v = I), and its derivative
       * in theta: the mean of the phases' stress-free volumes (thermal
       * expansion and transformation stretch, Algorithm 3, line 13) weighted
       * by their stiffness xi_i K_i (harmonic in J^2). The solid stream
       * material at plate temperature shrinks to about 0.93 of the melt's
       * volume. The u-phi-theta element projects the volume relative to it,
       * and the transfer carries it across a remesh.
       */
      StressFreeVolume
      stress_free_volume(const double theta, const PartState &part) const;

      /// The referential mass density rho_0 of @p part: that of the phase
      /// it starts in (PhaseMixtureResponse::density).
      double
      density(const PartState &part) const;

      /**
       * The caloric internal energy per referential volume (mJ/mm^3) of a
       * point of @p part at @p theta, from the energies (5.33)-(5.34):
       * rho_0 [(zeta c_mel + (1 - zeta) c_sol) theta_abs + zeta L_sol /
       * rho_sol]. With the difference-quotient melt rate, implicit Euler
       * changes it over a step by exactly the heat put in (no elastic
       * energies: a body at rest).
       */
      double
      internal_energy(const double theta, const PartState &part) const;

      /// zeta_mel(theta) of (5.10).
      double
      melt_fraction(const double theta) const;

      /// The solid's Young's modulus E_sol(theta) of (5.51) (held above the
      /// melt temperature).
      double
      solid_young_modulus(const double theta) const;

      const PhaseMixtureParameters &
      parameters() const
      {
        return coefficients;
      }

    private:
      PhaseMixtureParameters coefficients;
    };
  } // namespace materials
} // namespace surfin
