// Highly constrained rubber block (thesis 4.1.3.1), P1P1 with
// alpha_s^phi = K/10 and CPM: the thesis reports that PFEM and FEM give
// identical results while no connectivity changes occur. PFEM regenerates
// the mesh (constrained Delaunay + alpha shape) and transfers the history
// every step; FEM keeps the cells. Until the first connectivity change the
// two runs must agree bit for bit: the point placements, displacements,
// velocities and phi after that step are compared exactly, which checks the
// canonical mesh generation and the bitwise copy of coinciding quadrature
// points. In our reconstruction of the mesh the first edge flip comes at
// u_pre = 0.116 mm (the thesis reports none for K/10); from there the CPM
// transfer error separates the curves. On this 4 x 8 mesh the final forces
// differ by 7.2 %; more than 10 % would mean a larger transfer error than the
// one measured when this test was written (doc/benchmarks/
// highly_constrained_block_convergence.md has the error on finer meshes).
#include "solid_test_tools.h"

#include <algorithm>
#include <cmath>

namespace
{
  bool
  identical(const surfin::remeshing::PointCloud &a,
            const surfin::remeshing::PointCloud &b)
  {
    if (a.size() != b.size())
      return false;
    for (std::size_t p = 0; p < a.size(); ++p)
      if (a.X[p] != b.X[p] || a.u[p] != b.u[p] ||
          a.velocity[p] != b.velocity[p] || a.phi[p] != b.phi[p])
        return false;
    return true;
  }
} // namespace

int
main()
{
  try
    {
      const std::string scene = "highly_constrained_block";
      const auto        pfem  = test_tools::run_scene(scene,
                                              {"output/directory=pfem",
                                                       "output/vtu every=0",
                                                       "discretisation/method=PFEM"});
      const auto        fem   = test_tools::run_scene(scene,
                                             {"output/directory=fem",
                                                       "output/vtu every=0",
                                                       "discretisation/method=FEM"});

      const auto changed =
        test_tools::history_column("pfem", "n_changed_elements");
      const auto uy_pfem = test_tools::history_column("pfem", "monitor_uy");
      const auto first_change =
        std::find_if(changed.begin(), changed.end(), [](const double n) {
          return n > 0;
        });
      std::cout << "steps: PFEM " << pfem.n_steps << ", FEM " << fem.n_steps
                << std::endl;
      if (first_change == changed.end())
        {
          std::cout << "no remesh changes the connectivity: nothing to compare"
                    << std::endl;
          return 0;
        }
      const std::size_t step = first_change - changed.begin() + 1;
      std::cout << "first step whose remesh changes the connectivity: " << step
                << " (u_pre = " << -uy_pfem[step - 1] << " mm)" << std::endl;

      // Both runs again up to and including that step: the point data.
      surfin::remeshing::PointCloud pfem_cloud, fem_cloud;
      const std::string stop = "time/stop after steps=" + std::to_string(step);
      test_tools::run_scene(scene,
                            {"output/directory=pfem-short",
                             "output/vtu every=0",
                             "discretisation/method=PFEM",
                             stop},
                            &pfem_cloud);
      test_tools::run_scene(scene,
                            {"output/directory=fem-short",
                             "output/vtu every=0",
                             "discretisation/method=FEM",
                             stop},
                            &fem_cloud);
      std::cout << "PFEM = FEM bit for bit up to and including that step "
                   "(placements, displacements, velocities, phi): "
                << (identical(pfem_cloud, fem_cloud) ? "yes" : "no")
                << std::endl;

      const double gap =
        std::abs(pfem.final_reaction_force - fem.final_reaction_force) /
        std::abs(fem.final_reaction_force);
      std::cout << "final reaction force F_y [N/mm]: PFEM "
                << pfem.final_reaction_force << ", FEM "
                << fem.final_reaction_force
                << ", PFEM within 10 % of FEM: " << (gap < 0.1 ? "yes" : "no")
                << std::endl;
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
