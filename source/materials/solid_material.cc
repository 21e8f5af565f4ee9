#include <surfin/base/input_error.h>
#include <surfin/materials/solid_material.h>

namespace surfin
{
  namespace materials
  {
    void
    SolidLaw::parse_parameters(dealii::ParameterHandler &prm)
    {
      elastic_moduli.parse_parameters(prm);
      parse_coefficients(prm);
    }


    void
    SolidLaw::parse_coefficients(dealii::ParameterHandler &)
    {
    }


    void
    SolidLaw::require_unused(dealii::ParameterHandler &,
                             const std::string &) const
    {
    }


    base::ComponentRegistry<SolidLaw> &
    solid_law_registry()
    {
      static base::ComponentRegistry<SolidLaw> registry;
      return registry;
    }


    NeoHookeLaw::NeoHookeLaw(const ElasticModuli &moduli)
        : SolidLaw(moduli)
        , law(moduli.bulk_modulus, moduli.shear_modulus)
    {
    }


    void
    NeoHookeLaw::parse_coefficients(dealii::ParameterHandler &)
    {
      law = NeoHooke(moduli().bulk_modulus, moduli().shear_modulus);
    }


    void
    NeoHookeLaw::stress(const dealii::Tensor<2, 3> &F,
                        const PlasticState         &old,
                        dealii::Tensor<2, 3>       &P,
                        dealii::Tensor<4, 3>       *A,
                        PlasticState               *updated) const
    {
      if (A)
        law.stress_and_tangent(F, P, *A);
      else
        P = law.piola_stress(F);
      if (updated)
        *updated = old;
    }


    dealii::Tensor<2, 3>
    NeoHookeLaw::piola_stress(const dealii::Tensor<2, 3> &F,
                              const PlasticState &) const
    {
      return law.piola_stress(F);
    }


    J2PlasticityLaw::J2PlasticityLaw(const ElasticModuli &moduli,
                                     const ElasticEnergy  energy,
                                     const HardeningLaw  &hardening)
        : SolidLaw(moduli)
        , law(energy, moduli.bulk_modulus, moduli.shear_modulus, hardening)
    {
    }


    void
    J2PlasticityLaw::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "elastic energy",
        "(4.61)",
        dealii::Patterns::Selection("(4.61)|(3.24)"),
        "Elastic energy of the J2 plasticity: (4.61) Neo-Hooke type with "
        "the Mandel stress (4.62), or (3.24) the Neo-Hooke law of ABAQUS "
        "(volumetric coefficient K as in ABAQUS' D_1 = 2/K). Only with "
        "model = J2 plasticity.");
      prm.enter_subsection("hardening");
      HardeningLaw::declare_parameters(prm);
      prm.leave_subsection();
    }


    void
    J2PlasticityLaw::parse_coefficients(dealii::ParameterHandler &prm)
    {
      const ElasticEnergy energy =
        elastic_energy_from_name(prm.get("elastic energy"));
      HardeningLaw hardening;
      in_subsection(prm, "hardening", [&]() {
        hardening.parse_parameters(prm);
      });
      law = J2Plasticity(energy,
                         moduli().bulk_modulus,
                         moduli().shear_modulus,
                         hardening);
    }


    void
    J2PlasticityLaw::require_unused(dealii::ParameterHandler &prm,
                                    const std::string &chosen_model) const
    {
      require_parameter(prm.get("elastic energy") == "(4.61)",
                        "elastic energy",
                        "is given, but only model = J2 plasticity uses it "
                        "(model = " +
                          chosen_model + ")");
    }


    void
    J2PlasticityLaw::stress(const dealii::Tensor<2, 3> &F,
                            const PlasticState         &old,
                            dealii::Tensor<2, 3>       &P,
                            dealii::Tensor<4, 3>       *A,
                            PlasticState               *updated) const
    {
      PlasticState state;
      law.update(F, old, state, P, A);
      if (updated)
        *updated = state;
    }


    dealii::Tensor<2, 3>
    J2PlasticityLaw::piola_stress(const dealii::Tensor<2, 3> &F,
                                  const PlasticState         &state) const
    {
      return law.piola_stress(F, state);
    }


    namespace
    {
      const SolidLawRegistration<NeoHookeLaw>
        neo_hooke_registration("Neo-Hooke",
                               "compressible hyperelastic law (4.24)-(4.27).",
                               true);
      const SolidLawRegistration<J2PlasticityLaw> j2_registration(
        "J2 plasticity",
        "finite-strain Huber-Mises plasticity of section 4.4 (F = F_e F_p, "
        "exponential map, isotropic hardening of the subsection "
        "'hardening') with the elastic energy chosen by 'elastic energy'.");
    } // namespace


    void
    SolidMaterialParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      const auto &registry = solid_law_registry();
      registry.declare_choice(prm,
                              "model",
                              "The constitutive law.",
                              "libsurfin");
      ElasticModuli::declare_parameters(prm);
      registry.declare_parameters(prm);
    }


    void
    SolidMaterialParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string         model    = prm.get("model");
      const auto               &registry = solid_law_registry();
      std::shared_ptr<SolidLaw> chosen(registry.create(model));
      chosen->parse_parameters(prm);
      for (const std::string &other : registry.names())
        if (other != model)
          registry.create(other)->require_unused(prm, model);
      law = std::move(chosen);
    }
  } // namespace materials
} // namespace surfin
