// The material of the tangent tests: a nearly incompressible rubber
// (K = 501, G = 3.2296 MPa), or J2 plasticity with saturation hardening on
// the same moduli.
#pragma once

#include <surfin/materials/solid_material.h>

namespace test_tools
{
  inline surfin::materials::SolidMaterialParameters
  tangent_test_material(const bool plastic)
  {
    using namespace surfin::materials;
    ElasticModuli moduli;
    moduli.bulk_modulus  = 501.0;
    moduli.shear_modulus = 3.2296;
    SolidMaterialParameters material;
    if (plastic)
      {
        HardeningLaw hardening;
        hardening.type                 = HardeningLaw::Type::saturation_linear;
        hardening.initial_yield_stress = 0.02;
        hardening.saturation_stress    = 0.04;
        hardening.saturation_rate      = 10.0;
        hardening.hardening_modulus    = 0.1;
        material.law =
          std::make_shared<J2PlasticityLaw>(moduli,
                                            ElasticEnergy::neo_hooke,
                                            hardening);
      }
    else
      material.law = std::make_shared<NeoHookeLaw>(moduli);
    return material;
  }
} // namespace test_tools
