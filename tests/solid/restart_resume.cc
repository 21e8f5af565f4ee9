// A run interrupted and resumed from its restart file continues bit for bit:
// same history.csv, same final state (restart file) as the uninterrupted run.
// (1) Moderately constrained block, 16x16, P1P1 with BTM-ISO2 and large load
// steps so that the mesh connectivity changes and the transfer acts; a
// restart file every second step, resumed from the one after step 4, with
// the LU factors reused over the steps in between.
// (2) The thesis' elastoplastic Cook's membrane, P1P1 PFEM with point
// insertion: the plastic history (F_p, eps_p) and a point cloud that grows
// after the interruption.
// (3) Two blocks sliding on each other under friction, PFEM: the contact
// mesh and its active set rebuilt from the restart file.
#include "solid_test_tools.h"

#include <cstring>

namespace
{
  void
  check(const std::string              &scene,
        const std::vector<std::string> &common,
        const unsigned int              n_steps,
        const unsigned int              n_first)
  {
    auto with = [&](std::vector<std::string> extra) {
      extra.insert(extra.begin(), common.begin(), common.end());
      return extra;
    };
    test_tools::run_scene(scene,
                          with({"output/directory=" + scene + "-uninterrupted",
                                "time/stop after steps=" +
                                  std::to_string(n_steps)}));
    test_tools::run_scene(scene,
                          with({"output/directory=" + scene + "-interrupted",
                                "time/stop after steps=" +
                                  std::to_string(n_first)}));
    test_tools::run_scene(scene,
                          with({"output/directory=" + scene + "-interrupted",
                                "time/stop after steps=" +
                                  std::to_string(n_steps - n_first),
                                "restart/resume=true"}));

    const auto changed = test_tools::history_column(scene + "-uninterrupted",
                                                    "n_changed_elements");
    const auto inserted =
      test_tools::history_column(scene + "-uninterrupted", "n_points_inserted");
    double changes = 0, insertions_after = 0;
    for (const double c : changed)
      changes += c;
    for (std::size_t i = n_first; i < inserted.size(); ++i)
      insertions_after += inserted[i];
    std::cout << scene << ": steps " << changed.size() << std::endl;
    std::cout << "  connectivity changed on the way: "
              << (changes > 0 ? "yes" : "no") << std::endl;
    std::cout << "  points inserted after the interruption: "
              << (insertions_after > 0 ? "yes" : "no") << std::endl;
    const auto same = [&](const std::string &file) {
      return test_tools::same_file_content(scene + "-uninterrupted/" + file,
                                           scene + "-interrupted/" + file)
               ? "yes"
               : "no";
    };
    std::cout << "  history.csv identical: " << same("history.csv")
              << std::endl;
    std::cout << "  final restart files (all state) identical: "
              << same("restart.bin") << std::endl;
  }
} // namespace

int
main()
{
  try
    {
      check("moderately_constrained_block",
            {"geometry/columns=16",
             "geometry/rows=16",
             "point adaptivity/l_seed=3.125",
             "time/output interval=0.2",
             "time/initial time step=0.2",
             "restart/every=2",
             "output/vtu every=0"},
            8,
            4);
      check("cooks_membrane_thesis",
            {"output/vtu every=0",
             "point adaptivity/enable=true",
             "point adaptivity/insertion radius=plastic strain",
             "point adaptivity/l_seed=2.5"},
            95,
            85);
      check("contact_patch_test",
            {"output/vtu every=0",
             "discretisation/method=PFEM",
             "contact blocks/held in x=bottom and top edges",
             "contact blocks/top displacement x=0.02",
             "contact blocks/top displacement=-0.01",
             "contact/friction coefficient=0.2",
             "time/output interval=0.1",
             "time/initial time step=0.1",
             "restart/every=3"},
            10,
            5);
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
