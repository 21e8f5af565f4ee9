// The worked example of doc/extending.md, "Adding a material law": a law
// written outside the library, registered by name and chosen by
// "material/model" in a scene run of the PFEM solid.
//
// The law is Saint Venant-Kirchhoff, psi = lambda/2 (tr E)^2 + mu E:E with
// the Green-Lagrange strain E = (F^T F - I)/2, so S = lambda tr(E) I + 2 mu E
// and P = F S (e.g. Holzapfel, Nonlinear Solid Mechanics, section 6.5).
// Checked:
// 1. its tangent A = dP/dF against central differences of P, at a general
//    F, to 1e-6 relative (and the P of stress() against piola_stress());
// 2. a closed-form state: the block of highly_constrained_block.prm on
//    rollers (left u_x = 0, bottom u_y = 0, right free) stretched by u_y on
//    the whole top edge deforms homogeneously, F = diag(l1, l2, 1) with
//    l2 = 1 + u_top / H. The free right edge gives S_11 = 0, i.e.
//    E_11 = -lambda E_22 / (lambda + 2 mu), and the top force per unit
//    thickness is W l2 S_22 with S_22 = lambda (E_11 + E_22) + 2 mu E_22.
//    Every element holds a homogeneous state exactly, so the run must
//    match it to round-off with TRI3, TRI6 and P1P1, in FEM and PFEM mode;
// 3. that the choice takes effect: the same run with the Neo-Hooke law is
//    more than 1 % away from this closed form.
#include "solid_test_tools.h"

#include <surfin/materials/solid_material.h>

#include <cmath>
#include <iomanip>

namespace
{
  using namespace surfin;
  using dealii::Tensor;

  // 1. The law: stress and tangent at F, no history. Its moduli (K, G) are
  //    read by the base class; a law with coefficients of its own would
  //    declare them in declare_parameters() and read them in an override
  //    of parse_coefficients().
  class SaintVenantKirchhoff : public materials::SolidLaw
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &)
    {
    }

    void
    stress(const Tensor<2, 3>            &F,
           const materials::PlasticState &old,
           Tensor<2, 3>                  &P,
           Tensor<4, 3>                  *A,
           materials::PlasticState       *updated) const override
    {
      const double       mu     = moduli().shear_modulus;
      const double       lambda = moduli().bulk_modulus - 2.0 * mu / 3.0;
      const Tensor<2, 3> S      = second_piola_stress(F);
      P                         = F * S;
      const Tensor<2, 3> b      = F * transpose(F);
      if (A)
        // A_iJkL = delta_ik S_JL + F_iM C_MJNL F_kN with
        // C_MJNL = lambda delta_MJ delta_NL
        //          + mu (delta_MN delta_JL + delta_ML delta_JN).
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int J = 0; J < 3; ++J)
            for (unsigned int k = 0; k < 3; ++k)
              for (unsigned int L = 0; L < 3; ++L)
                {
                  (*A)[i][J][k][L] =
                    (i == k ? S[J][L] : 0.0) + lambda * F[i][J] * F[k][L] +
                    mu * (F[i][L] * F[k][J] + (J == L ? b[i][k] : 0.0));
                }
      if (updated)
        *updated = old;
    }

    Tensor<2, 3>
    piola_stress(const Tensor<2, 3> &F,
                 const materials::PlasticState &) const override
    {
      return F * second_piola_stress(F);
    }

  private:
    Tensor<2, 3>
    second_piola_stress(const Tensor<2, 3> &F) const
    {
      const double       mu     = moduli().shear_modulus;
      const double       lambda = moduli().bulk_modulus - 2.0 * mu / 3.0;
      const Tensor<2, 3> E =
        0.5 * (transpose(F) * F - dealii::unit_symmetric_tensor<3>());
      return lambda * trace(E) *
               Tensor<2, 3>(dealii::unit_symmetric_tensor<3>()) +
             2.0 * mu * E;
    }
  };

  // 2. The registration: from now on "material/model = Saint
  //    Venant-Kirchhoff" chooses it, in every material subsection. In the
  //    library this line sits at the end of the law's file in
  //    source/materials/.
  const materials::SolidLawRegistration<SaintVenantKirchhoff>
    registration("Saint Venant-Kirchhoff",
                 "psi = lambda/2 (tr E)^2 + mu E:E (doc/extending.md).");
} // namespace


int
main()
{
  try
    {
      const double K = 5.0, G = 3.0, W = 2.0, H = 1.0, u_top = 0.2;

      // 1. The tangent against central differences of P.
      {
        // The law as a parameter file chooses it.
        dealii::ParameterHandler prm;
        materials::SolidMaterialParameters::declare_parameters(prm);
        prm.set("model", "Saint Venant-Kirchhoff");
        prm.set("bulk modulus", K);
        prm.set("shear modulus", G);
        materials::SolidMaterialParameters material;
        material.parse_parameters(prm);
        const materials::SolidMaterial law(material);

        Tensor<2, 3> F;
        F[0][0] = 1.1, F[0][1] = 0.2, F[0][2] = -0.05;
        F[1][0] = -0.1, F[1][1] = 0.9, F[1][2] = 0.03;
        F[2][0] = 0.04, F[2][1] = 0.02, F[2][2] = 1.05;
        Tensor<2, 3> P;
        Tensor<4, 3> A;
        law.stress(F, {}, P, &A, nullptr);
        const double h     = 1e-6;
        double       error = 0.0, size = 0.0;
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int L = 0; L < 3; ++L)
            {
              Tensor<2, 3> F_plus = F, F_minus = F;
              F_plus[k][L] += h;
              F_minus[k][L] -= h;
              const Tensor<2, 3> dP =
                (law.piola_stress(F_plus, {}) - law.piola_stress(F_minus, {})) /
                (2.0 * h);
              for (unsigned int i = 0; i < 3; ++i)
                for (unsigned int J = 0; J < 3; ++J)
                  {
                    error = std::max(error, std::abs(dP[i][J] - A[i][J][k][L]));
                    size  = std::max(size, std::abs(A[i][J][k][L]));
                  }
            }
        std::cout << "tangent = central differences of P to 1e-6: "
                  << (error < 1e-6 * size ? "yes" : "no") << std::endl;
        std::cout << "stress() and piola_stress() give the same P: "
                  << ((P - law.piola_stress(F, {})).norm() <= 1e-14 * P.norm()
                        ? "yes"
                        : "no")
                  << std::endl;
      }

      // 2. The closed form of the stretched block.
      const double mu = G, lambda = K - 2.0 * G / 3.0;
      const double l2       = (H + u_top) / H;
      const double E22      = 0.5 * (l2 * l2 - 1.0);
      const double E11      = -lambda * E22 / (lambda + 2.0 * mu);
      const double S22      = lambda * (E11 + E22) + 2.0 * mu * E22;
      const double expected = W * l2 * S22;
      std::cout << std::setprecision(6)
                << "closed form: l1 = " << std::sqrt(1.0 + 2.0 * E11)
                << ", l2 = " << l2 << ", F_y = " << expected << " N/mm"
                << std::endl;
      const std::vector<std::string> block = {
        "material/model=Saint Venant-Kirchhoff",
        "material/bulk modulus=5",
        "material/shear modulus=3",
        "boundary conditions/right=none",
        "boundary conditions/bottom=uy",
        "boundary conditions/load end=2",
        "boundary conditions/load value=0.2",
        "time/end time=4",
        "time/initial time step=1",
        "time/output interval=1",
        "remeshing/alpha=1e6",
        "nonlinear solver/relative tolerance=1e-13"};
      test_tools::check_every_element(
        "highly_constrained_block",
        block,
        "F_y",
        [](const solid::RunSummary &s) { return s.final_reaction_force; },
        expected);

      // 3. The Neo-Hooke law on the same block.
      std::vector<std::string> neo_hooke = block;
      neo_hooke.front()                  = "material/model=Neo-Hooke";
      neo_hooke.push_back("output/directory=neo-hooke");
      neo_hooke.push_back("output/vtu every=0");
      const auto summary =
        test_tools::run_scene("highly_constrained_block", neo_hooke);
      std::cout << "Neo-Hooke more than 1 % away from this closed form: "
                << (std::abs(summary.final_reaction_force / expected - 1.0) >
                        0.01
                      ? "yes"
                      : "no")
                << std::endl;
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
}
