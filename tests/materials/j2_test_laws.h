// The hardening laws of the J2 tests: linear, Swift (3.23) and the
// saturation law of Simo & Armero's Cook's membrane.
#pragma once

#include <surfin/materials/j2_plasticity.h>

#include <array>

namespace j2_test
{
  inline std::array<surfin::materials::HardeningLaw, 3>
  hardening_laws(const double linear_modulus)
  {
    using surfin::materials::HardeningLaw;
    HardeningLaw linear, swift, saturation;
    linear.initial_yield_stress     = 0.45;
    linear.hardening_modulus        = linear_modulus;
    swift.type                      = HardeningLaw::Type::swift;
    swift.swift_coefficient         = 1.0;
    swift.swift_strain_offset       = 0.01;
    swift.swift_exponent            = 0.2;
    saturation.type                 = HardeningLaw::Type::saturation_linear;
    saturation.initial_yield_stress = 0.45;
    saturation.saturation_stress    = 0.715;
    saturation.saturation_rate      = 16.93;
    saturation.hardening_modulus    = 0.12924;
    return {{linear, swift, saturation}};
  }

  constexpr const char *hardening_names[3] = {"linear", "Swift", "saturation"};
} // namespace j2_test
