#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace surfin
{
  namespace materials
  {
    /**
     * The limit of the tangential contact traction, section 3.3:
     *  - Coulomb (3.19):         |t_T| <= mu p,
     *  - constant shear (3.20):  |t_T| <= m k_f,
     *  - combined (3.21):        |t_T| <= min(mu p, m k_f),
     * with the pressure p >= 0 and the shear yield strength k_f =
     * sigma_y0/sqrt(3) of the softer body (von Mises). Knows nothing of
     * meshes: the contact element asks it for the slip limit and its
     * derivative in p.
     */
    class FrictionLaw
    {
    public:
      enum class Type
      {
        coulomb,
        constant_shear,
        combined
      };

      Type   type                 = Type::coulomb;
      double coefficient          = 0.15;
      double friction_factor      = 0.0;
      double shear_yield_strength = 0.0;

      /// The largest |t_T| that sticks under the pressure @p p.
      double
      slip_limit(const double p) const;

      /// d slip_limit / d p.
      double
      slip_limit_slope(const double p) const;

      /// Declares "law", "coefficient" and "friction factor" in the current
      /// subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /**
       * Reads them; @p initial_yield_stress gives k_f. Throws InputError for
       * a negative coefficient or m outside [0, 1].
       */
      void
      parse_parameters(dealii::ParameterHandler &prm,
                       const double              initial_yield_stress);
    };
  } // namespace materials
} // namespace surfin
