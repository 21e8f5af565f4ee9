#include <surfin/base/input_error.h>
#include <surfin/materials/friction_law.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace materials
  {
    double
    FrictionLaw::slip_limit(const double p) const
    {
      const double pressure = std::max(p, 0.0);
      switch (type)
        {
          case Type::coulomb:
            return coefficient * pressure;
          case Type::constant_shear:
            return friction_factor * shear_yield_strength;
          case Type::combined:
          default:
            return std::min(coefficient * pressure,
                            friction_factor * shear_yield_strength);
        }
    }


    double
    FrictionLaw::slip_limit_slope(const double p) const
    {
      if (p <= 0.0)
        return 0.0;
      switch (type)
        {
          case Type::coulomb:
            return coefficient;
          case Type::constant_shear:
            return 0.0;
          case Type::combined:
          default:
            return coefficient * p < friction_factor * shear_yield_strength
                     ? coefficient
                     : 0.0;
        }
    }


    void
    FrictionLaw::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("law",
                        "Coulomb",
                        dealii::Patterns::Selection(
                          "Coulomb|constant shear|combined"),
                        "Limit of the tangential traction: Coulomb (3.19) "
                        "|t_T| <= mu p; constant shear (3.20) |t_T| <= m k_f; "
                        "combined (3.21) the smaller of both. k_f = sigma_y0 / "
                        "sqrt(3) of the sheet.");
      prm.declare_entry("coefficient",
                        "0.15",
                        dealii::Patterns::Double(),
                        "Coulomb coefficient mu (Coulomb and combined).");
      prm.declare_entry("friction factor",
                        "0",
                        dealii::Patterns::Double(),
                        "Friction factor m in [0, 1] of the constant-shear "
                        "part (constant shear and combined).");
    }


    void
    FrictionLaw::parse_parameters(dealii::ParameterHandler &prm,
                                  const double initial_yield_stress)
    {
      const std::string law = prm.get("law");
      type                  = law == "Coulomb"          ? Type::coulomb
                              : law == "constant shear" ? Type::constant_shear
                                                        : Type::combined;
      coefficient           = prm.get_double("coefficient");
      friction_factor       = prm.get_double("friction factor");
      require_parameter(coefficient >= 0.0,
                        "coefficient",
                        "must not be negative (is " + prm.get("coefficient") +
                          ")");
      require_parameter(friction_factor >= 0.0 && friction_factor <= 1.0,
                        "friction factor",
                        "must lie in [0, 1] (is " + prm.get("friction factor") +
                          ")");
      require_parameter(type == Type::coulomb || friction_factor > 0.0,
                        "friction factor",
                        "must be > 0 for law = " + law);
      shear_yield_strength = initial_yield_stress / std::sqrt(3.0);
    }
  } // namespace materials
} // namespace surfin
