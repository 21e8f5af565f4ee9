// Dirichlet recovery of point insertion (Algorithm 1, lines 24-26) in a
// whole run: the highly constrained block with point adaptivity (constant
// insertion radius, a = 1.1) to the full indentation of 0.2 mm. Points are
// inserted as the indenter flattens the elements below it, some of them on
// the indented edge; every point of that edge, old or new, must end with
// the indenter's prescribed u_y = -0.2 mm, and the fixed bottom points with
// u = 0.
#include "solid_test_tools.h"

int
main()
{
  try
    {
      dealii::ParameterHandler prm;
      surfin::solid::PFEMSolid::declare_parameters(prm);
      surfin::CommandLine command_line;
      command_line.parameter_file =
        test_tools::scene_file("highly_constrained_block");
      command_line.overrides = {"output/directory=results",
                                "output/vtu every=0",
                                "output/print timing=false",
                                "point adaptivity/enable=true",
                                "point adaptivity/l_seed=0.25",
                                "point adaptivity/insertion factor a=1.1"};
      surfin::read_parameters(prm, command_line);
      std::ostringstream       swallowed;
      auto *const              old_buffer = std::cout.rdbuf(swallowed.rdbuf());
      surfin::solid::PFEMSolid solid(prm);
      const auto               summary = solid.run();
      std::cout.rdbuf(old_buffer);

      const auto inserted =
        test_tools::history_column("results", "n_points_inserted");
      double n_inserted = 0;
      for (const double n : inserted)
        n_inserted += n;
      const auto  &cloud    = solid.point_cloud();
      unsigned int n_loaded = 0, n_bottom = 0;
      double       loaded_error = 0, bottom_error = 0;
      using Tag = surfin::solid::Scene::Tag;
      for (unsigned int p = 0; p < cloud.size(); ++p)
        {
          if (cloud.boundary_tags[p] & Tag::loaded)
            {
              ++n_loaded;
              loaded_error =
                std::max(loaded_error, std::abs(cloud.u[p][1] + 0.2));
            }
          if (cloud.boundary_tags[p] & Tag::bottom)
            {
              ++n_bottom;
              bottom_error = std::max(bottom_error, cloud.u[p].norm());
            }
        }
      std::cout << "run " << (summary.completed ? "completed" : "stopped")
                << ", points inserted " << n_inserted << ", final points "
                << cloud.size() << std::endl
                << "points on the indented edge: " << n_loaded
                << " (5 at the start)" << std::endl
                << "all of them at u_y = -0.2 mm (to 1e-12): "
                << (loaded_error < 1e-12 ? "yes" : "no") << std::endl
                << "bottom points: " << n_bottom
                << ", all at u = 0: " << (bottom_error < 1e-12 ? "yes" : "no")
                << std::endl
                << "final reaction force F_y = "
                << std::round(summary.final_reaction_force * 1000) / 1000
                << " N/mm" << std::endl;
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
