#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace surfin
{
  namespace materials
  {
    /**
     * Uniaxial (von Mises) yield stress sigma_y(eps_p) as a function of the
     * equivalent plastic strain eps_p:
     *  - linear (4.64):        sigma_y = s0 + H eps_p,
     *  - Swift (3.23):         sigma_y = K_s (eps_0 + eps_p)^n,
     *  - saturation + linear:  sigma_y = s0 + (s_inf - s0)(1 - exp(-delta
     *                          eps_p)) + H eps_p (Simo & Armero 1992, used by
     *                          the Cook's membrane reference).
     */
    class HardeningLaw
    {
    public:
      enum class Type
      {
        linear,
        swift,
        saturation_linear
      };

      Type   type                 = Type::linear;
      double initial_yield_stress = 1.0;
      double hardening_modulus    = 0.0;
      double saturation_stress    = 1.0;
      double saturation_rate      = 0.0;
      double swift_coefficient    = 1.0;
      double swift_strain_offset  = 1.0;
      double swift_exponent       = 0.0;

      double
      yield_stress(const double eps_p) const;

      /// d sigma_y / d eps_p.
      double
      hardening_slope(const double eps_p) const;

      /// Declares "law" and the coefficients of all laws in the current
      /// subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Throws InputError where the yield stress would be <= 0 or a
      /// coefficient is out of range.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /// The elastic energies psi_e(C_e) of the intermediate configuration.
    enum class ElasticEnergy
    {
      /**
       * (4.61): mu/2 (C_e:I - 3) + lambda (J_e^2 - 1)/4 - (lambda/2 + mu)
       * ln J_e, with the Mandel stress (4.62).
       */
      neo_hooke,
      /**
       * (3.24), the Neo-Hooke law of ABAQUS: K/2 (J_e - 1)^2 + mu/2
       * (J_e^{-2/3} C_e:I - 3). The thesis writes the volumetric
       * coefficient as lambda; ABAQUS defines it by D_1 = 2/K, so that K is
       * the initial bulk modulus; we follow ABAQUS, which ran the thesis'
       * wear runovers.
       */
      abaqus_neo_hooke
    };

    ElasticEnergy
    elastic_energy_from_name(const std::string &name);

    /// History of one material point: F_p (det F_p = 1) and eps_p.
    struct PlasticState
    {
      dealii::Tensor<2, 3> F_p   = dealii::unit_symmetric_tensor<3>();
      double               eps_p = 0.0;
    };

    /// The local Newton iteration of the return map did not converge (the
    /// global solver should cut the step).
    class ReturnMappingFailure : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * Finite-strain J2 plasticity of section 4.4: F = F_e . F_p (4.50),
     * isotropic elastic energy psi_e(C_e) and Mandel stress M = 2 C_e
     * dpsi_e/dC_e (4.53), Huber-Mises yield function on dev M, associated
     * flow and isotropic hardening (4.56), backward Euler for the plastic
     * strain (4.57) and the exponential map (4.60) for F_p, so that det F_p
     * = exp(tr(dev M)) = 1 exactly up to round-off.
     *
     * Scaling of the yield function: (4.54) measures ||dev M|| against Q0 +
     * H_lin k. We use the von Mises form
     *   Phi = sqrt(3/2) ||dev M|| - sigma_y(eps_p),
     *   F_p,n+1 = exp(sqrt(3/2) Delta eps_p dev M / ||dev M||) . F_p,n,
     * with eps_p the von Mises equivalent plastic strain, so that uniaxial
     * yield stresses and hardening curves (Swift (3.23), Simo & Armero) enter
     * unchanged. The thesis' parameters map by sigma_y0 = sqrt(3/2) Q0, H =
     * 3/2 H_lin (k = sqrt(3/2) eps_p).
     *
     * The return map solves the ten equations {R_F = F_p - exp(...) . F_p,n
     * = 0, Phi = 0} for {F_p, Delta eps_p}. Because psi_e is isotropic, N is
     * coaxial with the trial C_e, and the ten equations reduce to four in
     * the principal elastic logarithmic strains and Delta eps_p, solved by
     * Newton's method from the Hencky estimate (principal_return_map()). This
     * converges for any trial strain, where Newton's method in all ten
     * unknowns failed for one-step strains of a few per cent. The consistent
     * tangent (4.65) is written in the same principal axes (spectral form
     * of Simo 1992): the Kirchhoff stress is an isotropic function of the
     * trial b_e, d tau follows from the 3 x 3 derivative of the principal
     * return and the derivative of the eigenprojections, all analytical.
     *
     * The class works on 3x3 tensors and knows nothing of meshes; plane
     * strain passes F with F_33 = 1 (or the F_33 of a modified F~).
     */
    class J2Plasticity
    {
    public:
      J2Plasticity(const ElasticEnergy energy,
                   const double        bulk_modulus,
                   const double        shear_modulus,
                   const HardeningLaw &hardening);

      /**
       * The state at the end of a step with total deformation @p F starting
       * from @p old, the Piola stress @p P and, if @p A is not null, the
       * consistent tangent A_iJkL = dP_iJ/dF_kL. Returns whether the step
       * was plastic. Throws ReturnMappingFailure if the local Newton
       * iteration fails and std::domain_error if det F_e <= 0.
       */
      bool
      update(const dealii::Tensor<2, 3> &F,
             const PlasticState         &old,
             PlasticState               &updated,
             dealii::Tensor<2, 3>       &P,
             dealii::Tensor<4, 3>       *A) const;

      /// Elastic energy psi_e(C_e).
      template <typename Number>
      Number
      elastic_energy(const dealii::Tensor<2, 3, Number> &C_e) const;

      /// Mandel stress M = 2 C_e dpsi_e/dC_e ((4.62) for (4.61)).
      template <typename Number>
      dealii::Tensor<2, 3, Number>
      mandel_stress(const dealii::Tensor<2, 3, Number> &C_e) const;

      /// Phi = sqrt(3/2) ||dev M|| - sigma_y(eps_p) of a state under F.
      double
      yield_function(const dealii::Tensor<2, 3> &F,
                     const PlasticState         &state) const;

      /// Piola stress P = F_e^{-T} . M . F_p^{-T} (4.63) of a state under F.
      dealii::Tensor<2, 3>
      piola_stress(const dealii::Tensor<2, 3> &F,
                   const PlasticState         &state) const;

      double
      shear_modulus() const
      {
        return mu;
      }

      const HardeningLaw &
      hardening() const
      {
        return hardening_law;
      }

    private:
      ElasticEnergy energy_type;
      double        kappa;
      double        lambda;
      double        mu;
      HardeningLaw  hardening_law;

      /// The converged return map in principal axes: Delta eps_p and the
      /// principal components n_a of the flow direction dev M / |dev M|.
      struct PrincipalReturn
      {
        double                delta_eps = 0.0;
        std::array<double, 3> direction{};
        /// The principal elastic logarithmic strains eps_a.
        std::array<double, 3> strain{};
        /// d eps_a / d eps_trial,b.
        std::array<std::array<double, 3>, 3> strain_derivative{};
      };

      /// The return map for the principal elastic logarithmic strains
      /// @p eps_trial of the trial state. Throws ReturnMappingFailure.
      PrincipalReturn
      principal_return_map(const std::array<double, 3> &eps_trial,
                           const double                 eps_p_old) const;

      /**
       * The Mandel stress of both energies is M = a C_e + b I, a and b
       * functions of J_e = det F_e and I_1 = tr C_e: (4.62) a = mu, b =
       * lambda (J_e^2 - 1) / 2 - mu; (3.24) a = mu J_e^{-2/3}, b = K (J_e -
       * 1) J_e - a I_1 / 3. The stress and its tangents follow in closed
       * form from a, b and their partial derivatives.
       */
      struct StressCoefficients
      {
        double a   = 0.0;
        double b   = 0.0;
        double a_J = 0.0; ///< da/dJ_e
        double a_I = 0.0; ///< da/dI_1
        double b_J = 0.0; ///< db/dJ_e
        double b_I = 0.0; ///< db/dI_1
      };

      StressCoefficients
      stress_coefficients(const double J_e, const double I_1) const;

      /// The coefficients of an elastic deformation @p F_e (I_1 = F_e : F_e).
      StressCoefficients
      stress_coefficients(const dealii::Tensor<2, 3> &F_e) const;

      /// Principal Mandel stresses tau_a at the principal elastic
      /// logarithmic strains @p eps, and d tau_a / d eps_b if asked for.
      void
      principal_mandel_stress(
        const std::array<double, 3>          &eps,
        std::array<double, 3>                &tau,
        std::array<std::array<double, 3>, 3> *dtau_deps) const;

      /// P (4.63) at fixed F_p (G = F_p^{-1}, F_e = F G, @p k the
      /// coefficients of F_e) and, if @p A is not null, A = dP/dF: the
      /// elastic step. Throws std::domain_error where det F_e <= 0.
      void
      elastic_response(const dealii::Tensor<2, 3> &F,
                       const dealii::Tensor<2, 3> &G,
                       const dealii::Tensor<2, 3> &F_e,
                       const StressCoefficients   &k,
                       dealii::Tensor<2, 3>       &P,
                       dealii::Tensor<4, 3>       *A) const;

      /// Phi of an elastic deformation @p F_e (coefficients @p k) at the
      /// plastic strain @p eps_p.
      double
      yield_function(const dealii::Tensor<2, 3> &F_e,
                     const StressCoefficients   &k,
                     const double                eps_p) const;
    };


    template <typename Number>
    Number
    J2Plasticity::elastic_energy(const dealii::Tensor<2, 3, Number> &C_e) const
    {
      using std::cbrt;
      using std::log;
      using std::sqrt;
      const Number J_e = sqrt(determinant(C_e));
      const Number I_1 = trace(C_e);
      if (energy_type == ElasticEnergy::neo_hooke)
        return 0.5 * mu * (I_1 - 3.0) + lambda * (J_e * J_e - 1.0) / 4.0 -
               (lambda / 2.0 + mu) * log(J_e);
      const Number J_e_23 = cbrt(J_e * J_e);
      return 0.5 * kappa * (J_e - 1.0) * (J_e - 1.0) +
             0.5 * mu * (I_1 / J_e_23 - 3.0);
    }


    template <typename Number>
    dealii::Tensor<2, 3, Number>
    J2Plasticity::mandel_stress(const dealii::Tensor<2, 3, Number> &C_e) const
    {
      using std::cbrt;
      using std::sqrt;
      const Number                 J_e = sqrt(determinant(C_e));
      dealii::Tensor<2, 3, Number> M;
      if (energy_type == ElasticEnergy::neo_hooke)
        {
          // (4.62)
          M                       = mu * C_e;
          const Number volumetric = lambda * (J_e * J_e - 1.0) / 2.0 - mu;
          for (unsigned int i = 0; i < 3; ++i)
            M[i][i] += volumetric;
          return M;
        }
      // 2 C dpsi/dC of (3.24), with dJ/dC = J C^{-1}/2 and
      // d(J^{-2/3} I_1)/dC = J^{-2/3} (I - I_1 C^{-1}/3).
      const Number c = mu / cbrt(J_e * J_e);
      M              = c * C_e;
      const Number volumetric =
        kappa * (J_e - 1.0) * J_e - c * trace(C_e) / 3.0;
      for (unsigned int i = 0; i < 3; ++i)
        M[i][i] += volumetric;
      return M;
    }
  } // namespace materials
} // namespace surfin
