#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <surfin/materials/j2_plasticity.h>
#include <surfin/materials/neo_hooke.h>

#include <memory>
#include <string>

namespace surfin
{
  namespace materials
  {
    /// The constitutive model of a solid and its coefficients, chosen by
    /// name in the .prm subsection "material".
    struct SolidMaterialParameters
    {
      /// "Neo-Hooke" (hyperelastic (4.24)) or "J2 plasticity" (4.4).
      std::string   model = "Neo-Hooke";
      ElasticModuli moduli;
      ElasticEnergy elastic_energy = ElasticEnergy::neo_hooke;
      HardeningLaw  hardening;

      /// Declares "model", the moduli, "elastic energy" and the
      /// subsection "hardening" in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * A solid's stress response with its history: hyperelastic Neo-Hooke
     * (no history; the PlasticState passes through unchanged) or J2
     * plasticity. Works on 3x3 deformation gradients and knows nothing of
     * meshes.
     */
    class SolidMaterial
    {
    public:
      explicit SolidMaterial(const SolidMaterialParameters &parameters);

      /// Whether the model has plastic history.
      bool
      has_history() const
      {
        return plasticity != nullptr;
      }

      /**
       * Piola stress @p P at @p F, starting from the history @p old;
       * the tangent dP/dF into @p A if not null, the history at the end of
       * the step into @p updated if not null. Throws
       * ReturnMappingFailure or std::domain_error where the plastic return
       * map fails.
       */
      void
      stress(const dealii::Tensor<2, 3> &F,
             const PlasticState         &old,
             dealii::Tensor<2, 3>       &P,
             dealii::Tensor<4, 3>       *A,
             PlasticState               *updated) const;

      /// Piola stress at @p F of the history @p state as it is (no return
      /// map), e.g. for output of an accepted state.
      dealii::Tensor<2, 3>
      piola_stress(const dealii::Tensor<2, 3> &F,
                   const PlasticState         &state) const;

    private:
      NeoHooke                            hyperelastic;
      std::shared_ptr<const J2Plasticity> plasticity;
    };
  } // namespace materials
} // namespace surfin
