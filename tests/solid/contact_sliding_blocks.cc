// Coulomb friction of the contact domain method in full slip: the upper block
// of the patch-test scene pressed down by 0.01 and dragged by 0.02 (both
// edges held in x), so that the whole interface slides. Every interface node
// (the corners left out: they have no single normal) carries a shear
// traction of mu times its contact pressure (Coulomb, (2.52)) for mu = 0.2,
// and almost none for mu = 0. The upper body's horizontal reaction equals the
// sum of the contact forces on it (its equilibrium), with and without friction.
#include "solid_test_tools.h"


int
main()
{
  for (const double mu : {0.2, 0.0})
    {
      const auto summary =
        test_tools::run_scene("contact_patch_test",
                              {"contact blocks/held in x=bottom and top edges",
                               "contact blocks/top displacement x=0.02",
                               "contact blocks/top displacement=-0.01",
                               "contact/friction coefficient=" +
                                 std::to_string(mu),
                               "time/output interval=0.1",
                               "time/initial time step=0.1",
                               "output/directory=results",
                               "output/vtu every=0"});
      const auto nodes =
        test_tools::read_contact_nodes("results/contact-nodes-00010.csv");
      double x_min[2] = {1e30, 1e30}, x_max[2] = {-1e30, -1e30};
      for (const auto &node : nodes)
        {
          x_min[node.body] = std::min(x_min[node.body], node.x);
          x_max[node.body] = std::max(x_max[node.body], node.x);
        }
      unsigned int n_interior = 0, n_coulomb = 0;
      double       upper_force_x = 0.0;
      for (const auto &node : nodes)
        {
          if (node.body == 1)
            upper_force_x += node.force_x;
          if (node.x < x_min[node.body] + 1e-3 ||
              node.x > x_max[node.body] - 1e-3)
            continue;
          ++n_interior;
          const double ratio = std::abs(node.shear) / node.pressure;
          // Without friction a node still sees a small shear: its normal is
          // the mean of its two edges', and the elements of both bodies
          // push along their own base normals.
          n_coulomb +=
            mu > 0 ? std::abs(ratio / mu - 1.0) <= 0.01 : ratio <= 0.002;
        }
      const double F_x = summary.final_reaction_force_x,
                   F_y = summary.final_reaction_force;
      std::cout << "mu = " << mu << ": completed "
                << (summary.completed ? "yes" : "no") << "; interface nodes "
                << "with shear = mu pressure (1 %; mu = 0: below 0.002 "
                   "pressure): "
                << n_coulomb << " of " << n_interior
                << "; horizontal reaction of the upper body = "
                << "its contact forces (1e-8 of F_y): "
                << (std::abs(F_x + upper_force_x) <= 1e-8 * std::abs(F_y)
                      ? "yes"
                      : "no")
                << std::endl;
    }
}
