#include <surfin/base/input_error.h>
#include <surfin/materials/solid_material.h>

namespace surfin
{
  namespace materials
  {
    void
    SolidMaterialParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "model",
        "Neo-Hooke",
        dealii::Patterns::Selection("Neo-Hooke|J2 plasticity"),
        "Neo-Hooke: compressible hyperelastic law (4.24)-(4.27). J2 "
        "plasticity: finite-strain Huber-Mises plasticity of section 4.4 "
        "(F = F_e F_p, exponential map, isotropic hardening of the "
        "subsection 'hardening') with the elastic energy chosen below.");
      ElasticModuli::declare_parameters(prm);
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
    SolidMaterialParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      model = prm.get("model");
      moduli.parse_parameters(prm);
      elastic_energy = elastic_energy_from_name(prm.get("elastic energy"));
      if (model == "J2 plasticity")
        in_subsection(prm, "hardening", [&]() {
          hardening.parse_parameters(prm);
        });
      else
        require_parameter(prm.get("elastic energy") == "(4.61)",
                          "elastic energy",
                          "is given, but only model = J2 plasticity uses it "
                          "(model = " +
                            model + ")");
    }


    SolidMaterial::SolidMaterial(const SolidMaterialParameters &parameters)
        : hyperelastic(parameters.moduli.bulk_modulus,
                       parameters.moduli.shear_modulus)
    {
      if (parameters.model == "J2 plasticity")
        plasticity =
          std::make_shared<const J2Plasticity>(parameters.elastic_energy,
                                               parameters.moduli.bulk_modulus,
                                               parameters.moduli.shear_modulus,
                                               parameters.hardening);
    }


    void
    SolidMaterial::stress(const dealii::Tensor<2, 3> &F,
                          const PlasticState         &old,
                          dealii::Tensor<2, 3>       &P,
                          dealii::Tensor<4, 3>       *A,
                          PlasticState               *updated) const
    {
      if (plasticity)
        {
          PlasticState state;
          plasticity->update(F, old, state, P, A);
          if (updated)
            *updated = state;
          return;
        }
      if (A)
        hyperelastic.stress_and_tangent(F, P, *A);
      else
        P = hyperelastic.piola_stress(F);
      if (updated)
        *updated = old;
    }


    dealii::Tensor<2, 3>
    SolidMaterial::piola_stress(const dealii::Tensor<2, 3> &F,
                                const PlasticState         &state) const
    {
      if (plasticity)
        return plasticity->piola_stress(F, state);
      return hyperelastic.piola_stress(F);
    }
  } // namespace materials
} // namespace surfin
