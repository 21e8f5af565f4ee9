// The highly constrained rubber block (thesis 4.1.3.1) on a refined mesh,
// 16 x 32, against an independent discretisation of the same scene: mixed
// Q2-P1disc quadrilaterals in plain deal.II (mixed_quadrilateral_block.h,
// none of surfin's library), on the same 16 x 32 grid of edge length 1/16.
// The thesis' reference forces are withheld, and the study in
// doc/benchmarks/highly_constrained_block_convergence.md shows that at
// u_pre = 0.2 mm no mesh-converged force exists for this scene (every FEM
// discretisation inverts an element at the indenter corner on refinement);
// the comparison is therefore made at u_pre = 0.05 and 0.1 mm, where the
// mixed element's forces on 16 x 32 and 32 x 64 agree within 3 % and 0.3 %.
// The stated tolerances are the discretisation error that P1P1 (alpha_s =
// K/10) shows there in the study, converging from above: within 5 % at 0.05
// mm and 15 % at 0.1 mm, and above the reference.
//
// The same PFEM run is then continued to the full 0.2 mm, past the point
// where it used to stop (0.183 mm, a remesher failure), with the scene's
// alpha test: it must complete. On 32 x 64 (l_char = 0.025) the run used to
// stop at 0.125 mm; it must pass 0.13 mm (130 steps, to keep the test short;
// the study runs it to the end).
#include <iomanip>

#include "mixed_quadrilateral_block.h"
#include "solid_test_tools.h"

int
main()
{
  try
    {
      mixed_reference::MixedQuadrilateralBlock mixed(16, {});
      const auto reference = mixed.forces_at({-0.05, -0.1}, 0.01);
      std::cout << "Q2-P1disc 16 x 32: F(0.05) = " << std::setprecision(5)
                << reference[0] << ", F(0.1) = " << reference[1] << " N/mm"
                << std::endl;

      const std::vector<std::string> refined  = {"geometry/rows=16",
                                                 "geometry/columns=32",
                                                 "remeshing/l_char=0.05",
                                                 "output/vtu every=0"};
      auto                           settings = refined;
      settings.push_back("output/directory=p1p1");
      const auto summary =
        test_tools::run_scene("highly_constrained_block", settings);
      const auto force = test_tools::history_column("p1p1", "reaction_force_y");
      const auto uy    = test_tools::history_column("p1p1", "monitor_uy");
      for (const auto &[load, tolerance, f_reference] :
           {std::make_tuple(0.05, 0.05, reference[0]),
            std::make_tuple(0.1, 0.15, reference[1])})
        {
          const auto   at = std::find_if(uy.begin(), uy.end(), [&](double u) {
            return std::abs(u + load) < 1e-9;
          });
          const double f  = -force[at - uy.begin()];
          const double ratio = f / f_reference;
          std::cout << std::setprecision(5) << "P1P1 PFEM 16 x 32: F(" << load
                    << ") = " << f << ", ratio to the reference " << ratio
                    << ", above it and within " << 100 * tolerance << " %: "
                    << (ratio >= 1 && ratio <= 1 + tolerance ? "yes" : "no")
                    << std::endl;
        }
      std::cout << "P1P1 PFEM 16 x 32 reaches u_pre = 0.2 mm: "
                << (summary.completed && std::abs(uy.back() + 0.2) < 1e-9
                      ? "yes"
                      : "no")
                << ", rollbacks " << summary.n_rollbacks << std::endl;

      const auto finer = test_tools::run_scene("highly_constrained_block",
                                               {"geometry/rows=32",
                                                "geometry/columns=64",
                                                "remeshing/l_char=0.025",
                                                "output/vtu every=0",
                                                "time/stop after steps=130",
                                                "output/directory=p1p1-32"});
      std::cout << "P1P1 PFEM 32 x 64 passes u_pre = 0.13 mm: "
                << (std::abs(finer.final_monitor_uy + 0.13) < 1e-9 ? "yes"
                                                                   : "no")
                << ", rollbacks " << finer.n_rollbacks << std::endl;
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
