#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <surfin/base/component_registry.h>
#include <surfin/materials/j2_plasticity.h>
#include <surfin/materials/neo_hooke.h>

#include <limits>
#include <memory>
#include <string>

namespace surfin
{
  namespace materials
  {
    /**
     * A solid's constitutive law: the Piola stress and its tangent at a 3x3
     * deformation gradient (plane strain passes F_33 = 1), with the history
     * of a PlasticState. Laws know nothing of meshes. Every law has the
     * elastic moduli K and G, which the solvers also use for the P1P1
     * stabilisation and the contact stabilisation (4.41).
     *
     * Laws are chosen by name in "material/model". Each registers itself
     * with a SolidLawRegistration object in its own file; its static
     * declare_parameters() declares its coefficients in the material
     * subsection (next to "model" and the moduli), and parse_coefficients()
     * reads them. doc/extending.md walks through adding one.
     */
    class SolidLaw
    {
    public:
      virtual ~SolidLaw() = default;

      /// Reads the moduli and the law's coefficients from the material
      /// subsection (the current one).
      void
      parse_parameters(dealii::ParameterHandler &prm);

      const ElasticModuli &
      moduli() const
      {
        return elastic_moduli;
      }

      /// Whether the law has history (a PlasticState that changes).
      virtual bool
      has_history() const
      {
        return false;
      }

      /**
       * Piola stress @p P at @p F, starting from the history @p old; the
       * tangent dP/dF into @p A if not null, the history at the end of the
       * step into @p updated if not null. Throws ReturnMappingFailure or
       * std::domain_error where the law cannot be evaluated.
       */
      virtual void
      stress(const dealii::Tensor<2, 3> &F,
             const PlasticState         &old,
             dealii::Tensor<2, 3>       &P,
             dealii::Tensor<4, 3>       *A,
             PlasticState               *updated) const = 0;

      /// Piola stress at @p F of the history @p state as it is (no update),
      /// e.g. for the output of an accepted state.
      virtual dealii::Tensor<2, 3>
      piola_stress(const dealii::Tensor<2, 3> &F,
                   const PlasticState         &state) const = 0;

      /// The initial yield stress (the shear limit k_f of the wear
      /// application's friction); infinite for a law that does not yield.
      virtual double
      initial_yield_stress() const
      {
        return std::numeric_limits<double>::infinity();
      }

      /**
       * Called for every law other than the chosen @p chosen_model: throws
       * an InputError if a parameter that only this law reads is set, so
       * that a file does not silently set coefficients nobody uses.
       */
      virtual void
      require_unused(dealii::ParameterHandler &prm,
                     const std::string        &chosen_model) const;

    protected:
      SolidLaw() = default;
      explicit SolidLaw(const ElasticModuli &moduli)
          : elastic_moduli(moduli)
      {
      }

      /// Reads the coefficients beyond the moduli. The moduli are read
      /// already: what the law derives from them is set up here too.
      virtual void
      parse_coefficients(dealii::ParameterHandler &prm);

    private:
      ElasticModuli elastic_moduli;
    };


    /// The laws, chosen by name in "material/model".
    base::ComponentRegistry<SolidLaw> &
    solid_law_registry();

    /// Registers a law by name (base::Registration): an object of this type
    /// at namespace scope in the law's file.
    template <typename Law>
    using SolidLawRegistration = base::Registration<Law, &solid_law_registry>;


    /// The compressible Neo-Hooke law (4.24)-(4.27), without history.
    class NeoHookeLaw : public SolidLaw
    {
    public:
      explicit NeoHookeLaw(const ElasticModuli &moduli = ElasticModuli());

      static void
      declare_parameters(dealii::ParameterHandler &)
      {
      }

      void
      stress(const dealii::Tensor<2, 3> &F,
             const PlasticState         &old,
             dealii::Tensor<2, 3>       &P,
             dealii::Tensor<4, 3>       *A,
             PlasticState               *updated) const override;

      dealii::Tensor<2, 3>
      piola_stress(const dealii::Tensor<2, 3> &F,
                   const PlasticState         &state) const override;

    protected:
      /// Sets the Lame parameters from the moduli read.
      void
      parse_coefficients(dealii::ParameterHandler &prm) override;

    private:
      NeoHooke law;
    };


    /// Finite-strain J2 plasticity of section 4.4 (J2Plasticity) with the
    /// elastic energy (4.61) or (3.24) and an isotropic hardening law.
    class J2PlasticityLaw : public SolidLaw
    {
    public:
      explicit J2PlasticityLaw(
        const ElasticModuli &moduli    = ElasticModuli(),
        const ElasticEnergy  energy    = ElasticEnergy::neo_hooke,
        const HardeningLaw  &hardening = HardeningLaw());

      /// Declares "elastic energy" and the subsection "hardening".
      static void
      declare_parameters(dealii::ParameterHandler &prm);

      bool
      has_history() const override
      {
        return true;
      }

      void
      stress(const dealii::Tensor<2, 3> &F,
             const PlasticState         &old,
             dealii::Tensor<2, 3>       &P,
             dealii::Tensor<4, 3>       *A,
             PlasticState               *updated) const override;

      dealii::Tensor<2, 3>
      piola_stress(const dealii::Tensor<2, 3> &F,
                   const PlasticState         &state) const override;

      double
      initial_yield_stress() const override
      {
        return law.hardening().yield_stress(0.0);
      }

      void
      require_unused(dealii::ParameterHandler &prm,
                     const std::string        &chosen_model) const override;

    protected:
      void
      parse_coefficients(dealii::ParameterHandler &prm) override;

    private:
      J2Plasticity law;
    };


    /// The law of a solid as the .prm subsection "material" gives it.
    struct SolidMaterialParameters
    {
      /// The law, with its moduli and coefficients.
      std::shared_ptr<const SolidLaw> law = std::make_shared<NeoHookeLaw>();

      const ElasticModuli &
      moduli() const
      {
        return law->moduli();
      }

      /// Declares "model", the moduli and the coefficients of every
      /// registered law in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };


    /// The law of a solid as the elements evaluate it: a copyable handle
    /// of a SolidLaw, shared by the elements that use it.
    class SolidMaterial
    {
    public:
      explicit SolidMaterial(const SolidMaterialParameters &parameters)
          : law(parameters.law)
      {
      }

      bool
      has_history() const
      {
        return law->has_history();
      }

      /// SolidLaw::stress().
      void
      stress(const dealii::Tensor<2, 3> &F,
             const PlasticState         &old,
             dealii::Tensor<2, 3>       &P,
             dealii::Tensor<4, 3>       *A,
             PlasticState               *updated) const
      {
        law->stress(F, old, P, A, updated);
      }

      /// SolidLaw::piola_stress().
      dealii::Tensor<2, 3>
      piola_stress(const dealii::Tensor<2, 3> &F,
                   const PlasticState         &state) const
      {
        return law->piola_stress(F, state);
      }

    private:
      std::shared_ptr<const SolidLaw> law;
    };
  } // namespace materials
} // namespace surfin
