// Contact patch test (as code_aster SSNP121 / the solids4foam patch test):
// two blocks with non-matching meshes (10 x 10 and 11 x 11 cells), E = 2e6,
// nu = 0, plane strain, total height 2, the top moved down by 0.1, the
// bottom fixed in y, frictionless. The contact domain method must pass on a
// uniform pressure. The reference is the homogeneous state at the stretch
// 0.95: SSNP121's 1e5 is the linear-elastic E * 0.05; the finite-strain
// Neo-Hooke law gives sigma_yy = G (s - 1/s) = 1.0263e5 (its closed form, from
// the law itself here). Checked for TRI3 and P1P1, FEM and PFEM, and TRI6
// PFEM (its contact acts on the corners, and the mid-edge nodes of edges in
// the contact mesh follow their corners, see doc/pfem_solid.md): the top
// reaction per width and every active element's pressure within 1 % of it
// (measured: to 1e-6), every interface edge of both blocks in contact, and
// the points where the homogeneous state puts them.
#include "solid_test_tools.h"

#include <surfin/materials/solid_material.h>

#include <iomanip>

int
main()
{
  // The homogeneous state of the law: F = diag(1, s, 1).
  surfin::materials::SolidMaterialParameters material;
  material.law = std::make_shared<surfin::materials::NeoHookeLaw>(
    surfin::materials::ElasticModuli{2.0e6 / 3.0, 1.0e6});
  const surfin::materials::SolidMaterial law(material);
  const double                           s = 1.9 / 2.0;
  dealii::Tensor<2, 3>                   F;
  F[0][0] = 1.0, F[1][1] = s, F[2][2] = 1.0;
  const double p = -law.piola_stress(F, {})[1][1];
  std::cout << std::setprecision(5) << "homogeneous pressure " << p
            << " (linear elasticity: 1e5)" << std::endl;

  // TRI6 only in PFEM (its FEM is total Lagrangian, without contact).
  const std::vector<std::pair<std::string, std::string>> runs = {
    {"TRI3", "FEM"},
    {"TRI3", "PFEM"},
    {"P1P1", "FEM"},
    {"P1P1", "PFEM"},
    {"TRI6", "PFEM"}};
  for (const auto &[element, method] : runs)
    {
      surfin::remeshing::PointCloud cloud;
      const auto                    summary =
        test_tools::run_scene("contact_patch_test",
                              {"discretisation/element=" + element,
                               "discretisation/method=" + method,
                               "output/directory=results",
                               "output/vtu every=0"},
                              &cloud);
      const double reaction = -summary.final_reaction_force / 1.0;
      const auto  &contact  = summary.contact;
      // Lower block: u_y = (s - 1) y; upper block the same, shifted by the
      // lower block's shortening.
      double position_error = 0.0;
      for (unsigned int i = 0; i < cloud.size(); ++i)
        {
          const double y0 = cloud.X[i][1] - cloud.u[i][1];
          position_error =
            std::max(position_error, std::abs(cloud.u[i][1] - (s - 1.0) * y0));
        }
      std::cout << element << " " << method << ": " << summary.n_steps
                << " steps, completed " << (summary.completed ? "yes" : "no")
                << "; reaction / width within 1 %: "
                << (std::abs(reaction - p) <= 0.01 * p ? "yes" : "no")
                << ", to 1e-6: "
                << (std::abs(reaction - p) <= 1e-6 * p ? "yes" : "no")
                << "; active contact elements " << contact.n_active << " of "
                << contact.n_elements << " (interface edges: 10 + 11)"
                << "; pressure of every active element within 1 %: "
                << (std::abs(contact.min_pressure - p) <= 0.01 * p &&
                        std::abs(contact.max_pressure - p) <= 0.01 * p
                      ? "yes"
                      : "no")
                << ", to 1e-6: "
                << (std::abs(contact.min_pressure - p) <= 1e-6 * p &&
                        std::abs(contact.max_pressure - p) <= 1e-6 * p
                      ? "yes"
                      : "no")
                << "; points in the homogeneous state to 1e-8: "
                << (position_error <= 1e-8 ? "yes" : "no") << std::endl;
    }
}
