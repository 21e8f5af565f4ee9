// The elastic tool (b) on its own: a flat tool (depth lambda, bottom fixed,
// periodic in x and z) under the uniform pressure p on its
// surface, as the consistent nodal forces on the wear grid. The layer is
// then in uniaxial strain, and its surface sinks by
//   delta = -p H (1 + nu)(1 - 2 nu) / (E (1 - nu))
// at every grid node: with eps_xx = eps_zz = 0, sigma_yy = (lambda + 2 mu)
// eps_yy = -p, and lambda + 2 mu = E (1 - nu) / ((1 + nu)(1 - 2 nu)) is the
// constrained modulus. Q1 elements represent the uniform strain exactly:
// within 1e-8 in 2d and 3d.
#include <deal.II/base/parameter_handler.h>

#include <surfin/wear/elastic_tool.h>
#include <surfin/wear/tool_surface.h>

#include <cmath>
#include <fstream>
#include <iostream>

using namespace surfin::wear;

template <int dim>
double
largest_error(const double p)
{
  ToolSurfaceParameters surface_parameters;
  surface_parameters.shape           = "flat";
  surface_parameters.wavelength      = 0.2;
  surface_parameters.invariant_width = 0.04;
  const double     grid_spacing      = 0.01;
  ToolSurface<dim> surface(surface_parameters, 2 * grid_spacing, grid_spacing);
  ToolModelParameters model;
  model.model = "elastic";
  const ElasticTool<dim> tool(surface, model, 2 * grid_spacing);

  std::array<std::vector<double>, dim> forces;
  for (auto &f : forces)
    f.assign(surface.n_grid_nodes(), 0.0);
  for (unsigned int i = 0; i < surface.n_grid_nodes(); ++i)
    forces[1][i] = -p * surface.grid_node_area(i);
  const std::vector<double> delta = tool.deflection(forces);

  const double E = model.youngs_modulus, nu = model.poisson_ratio;
  const double H = model.depth_factor * surface_parameters.period_x();
  const double exact =
    -p * H * (1.0 + nu) * (1.0 - 2.0 * nu) / (E * (1.0 - nu));
  double error = 0.0;
  for (const double d : delta)
    error = std::max(error, std::abs(d - exact) / std::abs(exact));
  std::cout << dim << "d: " << tool.n_cells() << " cells, delta = " << delta[0]
            << ", exact " << exact << ", error " << error << std::endl;
  return error;
}

int
main()
{
  std::ofstream out("output");
  for (const int dim : {2, 3})
    {
      const double error =
        dim == 2 ? largest_error<2>(250.0) : largest_error<3>(250.0);
      out << dim
          << "d: uniform pressure, surface deflection of the uniaxial-strain "
             "layer at every grid node within 1e-8: "
          << (error < 1e-8 ? "yes" : "no") << '\n';
    }
}
