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
    surfin::materials::SolidMaterialParameters material;
    material.moduli.bulk_modulus  = 501.0;
    material.moduli.shear_modulus = 3.2296;
    if (plastic)
      {
        material.model = "J2 plasticity";
        material.hardening.type =
          surfin::materials::HardeningLaw::Type::saturation_linear;
        material.hardening.initial_yield_stress = 0.02;
        material.hardening.saturation_stress    = 0.04;
        material.hardening.saturation_rate      = 10.0;
        material.hardening.hardening_modulus    = 0.1;
      }
    return material;
  }
} // namespace test_tools
