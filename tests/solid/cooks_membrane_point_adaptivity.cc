// Point insertion and removal (Algorithm 1, strain-dependent insertion
// radius (4.48)) in the PFEM run of the thesis' elastoplastic Cook's
// membrane (P1P1): points are inserted only where the plastic strain has
// lowered the insertion radius (none in the elastic first half of the load),
// the run reaches the end, and the tip displacement stays within 1 % of the
// run without adaptivity.
#include "solid_test_tools.h"

#include <numeric>

int
main()
{
  try
    {
      const std::string scene = "cooks_membrane_thesis";
      const auto        plain =
        test_tools::run_scene(scene,
                              {"output/directory=plain", "output/vtu every=0"});
      const auto adapted =
        test_tools::run_scene(scene,
                              {"output/directory=adapted",
                               "output/vtu every=0",
                               "point adaptivity/enable=true",
                               "point adaptivity/insertion radius=plastic "
                               "strain",
                               "point adaptivity/l_seed=2.5"});
      const auto inserted =
        test_tools::history_column("adapted", "n_points_inserted");
      const auto removed =
        test_tools::history_column("adapted", "n_points_removed");
      const auto points = test_tools::history_column("adapted", "n_points");
      std::cout << "adapted run: "
                << (adapted.completed ? "ran to the end" : "stopped")
                << ", points " << points.front() << " -> " << points.back()
                << ", inserted "
                << std::accumulate(inserted.begin(), inserted.end(), 0.0)
                << ", removed "
                << std::accumulate(removed.begin(), removed.end(), 0.0)
                << std::endl;
      std::cout << "no insertion in the first half of the load: "
                << (std::accumulate(inserted.begin(),
                                    inserted.begin() + inserted.size() / 2,
                                    0.0) == 0
                      ? "yes"
                      : "no")
                << std::endl;
      std::cout << "tip u_y within 1 % of the run without adaptivity: "
                << (std::abs(adapted.final_monitor_uy / plain.final_monitor_uy -
                             1) < 0.01
                      ? "yes"
                      : "no")
                << std::endl;
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
