#pragma once

#include <deal.II/base/parameter_handler.h>

namespace surfin
{
  namespace remeshing
  {
    /**
     * The fracture-sensitive alpha of section 4.3.3 (figure 4.20): the
     * alpha of the shape detection is scaled down with the averaged
     * equivalent plastic strain of a triangle, so that the alpha test
     * opens the body where the material is damaged (a ductile damage
     * criterion in its simplest form). The scale is 1 up to the onset
     * strain, falls linearly to the minimum factor at the failure strain
     * and stays there.
     *
     * Defaults: the onset at eps_p = 1.5 is figure 4.20's; the figure's
     * falling branch is not in the text. Failure at 3.0 (twice the onset)
     * and the minimum factor 0.3 make the fall gradual (the thesis: "the
     * gradual reduction ... provides more control over the process") and
     * end below the circumradius-to-edge ratio of any triangle (at least
     * 1/sqrt(3) = 0.58 for an equilateral one), so that a triangle whose
     * corners all passed the failure strain is always removed, as an
     * element deletion would.
     */
    struct MaterialSeparationParameters
    {
      bool   enable         = false;
      double onset_strain   = 1.5;
      double failure_strain = 3.0;
      double minimum_factor = 0.3;

      /// The scale of alpha at the averaged equivalent plastic strain
      /// @p plastic_strain.
      double
      alpha_factor(const double plastic_strain) const;

      /// Declares "enable", "onset strain", "failure strain" and "minimum
      /// factor" in the current subsection.
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Reads them; an InputError for a failure strain not above the
      /// onset or a minimum factor outside (0, 1].
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace remeshing
} // namespace surfin
