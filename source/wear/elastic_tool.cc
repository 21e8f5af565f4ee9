#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/vector_tools.h>

#include <surfin/base/input_error.h>
#include <surfin/wear/block_mesh.h>
#include <surfin/wear/elastic_tool.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace wear
  {
    void
    ToolModelParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("model",
                        "rigid",
                        dealii::Patterns::Selection("rigid|elastic"),
                        "The tool: rigid (a), a height field that only wear "
                        "changes, or elastic (b), a linear elastic body under "
                        "the same surface whose deflection the contact sees "
                        "(coupled with the sheet in every increment).");
      prm.enter_subsection("elastic body");
      prm.declare_entry("Young's modulus",
                        "210000",
                        dealii::Patterns::Double(),
                        "E of the elastic tool (MPa).");
      prm.declare_entry("Poisson's ratio",
                        "0.3",
                        dealii::Patterns::Double(),
                        "nu of the elastic tool.");
      prm.declare_entry("depth factor",
                        "1",
                        dealii::Patterns::Double(),
                        "Depth of the elastic tool below its surface, in "
                        "lambda (the deflection of a periodic surface load "
                        "decays within about lambda / 2).");
      prm.declare_entry("coupling tolerance",
                        "1e-6",
                        dealii::Patterns::Double(),
                        "The sheet and the tool are solved in turn within an "
                        "increment until the surface deflection changes by "
                        "less than this times l_e.");
      prm.declare_entry("max coupling iterations",
                        "30",
                        dealii::Patterns::Integer(1),
                        "Sheet/tool iterations of an increment before it is "
                        "cut back.");
      prm.leave_subsection();
    }


    void
    ToolModelParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      model = prm.get("model");
      prm.enter_subsection("elastic body");
      youngs_modulus = get_positive_double(prm, "Young's modulus");
      poisson_ratio  = prm.get_double("Poisson's ratio");
      require_parameter(poisson_ratio > -1.0 && poisson_ratio < 0.5,
                        "Poisson's ratio",
                        "must lie in (-1, 0.5) (is " +
                          prm.get("Poisson's ratio") + ")");
      depth_factor            = get_positive_double(prm, "depth factor");
      coupling_tolerance      = get_positive_double(prm, "coupling tolerance");
      max_coupling_iterations = prm.get_integer("max coupling iterations");
      prm.leave_subsection();
    }


    template <int dim>
    ElasticTool<dim>::ElasticTool(const ToolSurface<dim>    &surface,
                                  const ToolModelParameters &parameters,
                                  const double               element_size)
        : surface(surface)
        , parameters(parameters)
        , depth(parameters.depth_factor * surface.parameters().period_x())
        , fe(dealii::FE_Q<dim>(1), dim)
        , dof_handler(triangulation)
    {
      const auto [n_x, n_z] = surface.grid_cells();
      const double length   = 3.0 * surface.parameters().period_x();
      std::vector<std::vector<double>> steps(dim);
      steps[0] = std::vector<double>(n_x, length / n_x);
      steps[1] = graded_steps(depth, length / n_x, 3.0 * element_size);
      std::reverse(steps[1].begin(), steps[1].end());
      dealii::Point<dim> p1, p2;
      p1[1] = -depth;
      p2[0] = length;
      if (dim == 3)
        {
          steps[2] =
            std::vector<double>(n_z, surface.parameters().period_z() / n_z);
          p2[dim - 1] = surface.parameters().period_z();
        }
      // colorize: ends x = 0 / 3 lambda are 0 / 1, bottom / top 2 / 3, z = 0
      // / lambda_lat 4 / 5.
      dealii::GridGenerator::subdivided_hyper_rectangle(
        triangulation, steps, p1, p2, true);
      initial_vertices = triangulation.get_vertices();

      dof_handler.distribute_dofs(fe);
      constraints.clear();
      // Periodic in x (the 3 lambda of the tool; the sheet's periodic
      // images load it with period lambda) and in z; fixed at the bottom.
      make_x_z_periodicity_constraints(dof_handler, constraints);
      dealii::VectorTools::interpolate_boundary_values(
        dof_handler, 2, dealii::Functions::ZeroFunction<dim>(dim), constraints);
      constraints.close();

      dealii::DynamicSparsityPattern dsp(dof_handler.n_dofs());
      dealii::DoFTools::make_sparsity_pattern(dof_handler,
                                              dsp,
                                              constraints,
                                              false);
      sparsity_pattern.copy_from(dsp);

      // The top vertex of every grid node.
      const double h_x = length / n_x;
      const double h_z = dim == 3 ? surface.parameters().period_z() / n_z : 1.0;
      grid_dofs.resize(surface.n_grid_nodes());
      std::vector<bool> found(surface.n_grid_nodes(), false);
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == 3)
            for (const unsigned int v : cell->face(f)->vertex_indices())
              {
                const auto        &X  = cell->face(f)->vertex(v);
                const unsigned int ix = std::lround(X[0] / h_x);
                const unsigned int iz =
                  dim == 3 ? std::lround(X[dim - 1] / h_z) : 0;
                if (iz >= n_z)
                  continue; // the periodic copy of iz = 0
                const unsigned int node = ix * n_z + iz;
                for (unsigned int c = 0; c < dim; ++c)
                  grid_dofs[node][c] = cell->face(f)->vertex_dof_index(v, c);
                found[node] = true;
              }
      AssertThrow(std::all_of(found.begin(),
                              found.end(),
                              [](bool b) { return b; }),
                  dealii::ExcMessage("a grid node without a tool vertex"));
      update_geometry();
    }


    template <int dim>
    void
    ElasticTool<dim>::update_geometry()
    {
      // Vertex v at height fraction s = (y + depth) / depth of the flat
      // block moves to y + s h(x, z).
      std::vector<bool> moved(triangulation.n_vertices(), false);
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const unsigned int v : cell->vertex_indices())
          if (!moved[cell->vertex_index(v)])
            {
              const dealii::Point<dim> &X =
                initial_vertices[cell->vertex_index(v)];
              const double       s = (X[1] + depth) / depth;
              dealii::Point<dim> x = X;
              x[1] +=
                s * surface.height(ToolSurface<dim>::surface_coordinates(X));
              cell->vertex(v)              = x;
              moved[cell->vertex_index(v)] = true;
            }
      assemble_and_factorize();
    }


    template <int dim>
    void
    ElasticTool<dim>::assemble_and_factorize()
    {
      stiffness.reinit(sparsity_pattern);
      const double E = parameters.youngs_modulus, nu = parameters.poisson_ratio;
      const double lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
      const double mu     = E / (2.0 * (1.0 + nu));
      const dealii::QGauss<dim> quadrature(2);
      dealii::FEValues<dim>     fe_values(
        fe, quadrature, dealii::update_gradients | dealii::update_JxW_values);
      const dealii::FEValuesExtractors::Vector     displacement(0);
      const unsigned int                           n = fe.n_dofs_per_cell();
      dealii::FullMatrix<double>                   K_cell(n, n);
      std::vector<dealii::types::global_dof_index> dofs(n);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          K_cell = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              {
                const auto eps_i =
                  fe_values[displacement].symmetric_gradient(i, q);
                const double div_i = fe_values[displacement].divergence(i, q);
                for (unsigned int j = 0; j < n; ++j)
                  K_cell(i, j) +=
                    (lambda * div_i * fe_values[displacement].divergence(j, q) +
                     2.0 * mu *
                       (eps_i *
                        fe_values[displacement].symmetric_gradient(j, q))) *
                    fe_values.JxW(q);
              }
          cell->get_dof_indices(dofs);
          constraints.distribute_local_to_global(K_cell, dofs, stiffness);
        }
      factors.initialize(stiffness);
    }


    template <int dim>
    std::vector<double>
    ElasticTool<dim>::deflection(
      const std::array<std::vector<double>, dim> &nodal_forces) const
    {
      dealii::Vector<double> load(dof_handler.n_dofs()),
        v(dof_handler.n_dofs());
      for (unsigned int i = 0; i < grid_dofs.size(); ++i)
        for (unsigned int c = 0; c < dim; ++c)
          load[grid_dofs[i][c]] += nodal_forces[c][i];
      constraints.condense(load);
      factors.vmult(v, load);
      constraints.distribute(v);
      std::vector<double> delta(grid_dofs.size());
      for (unsigned int i = 0; i < grid_dofs.size(); ++i)
        {
          const auto xi       = surface.grid_node(i);
          const auto gradient = surface.gradient(xi);
          delta[i] = v[grid_dofs[i][1]] - gradient[0] * v[grid_dofs[i][0]];
          if (dim == 3)
            delta[i] -= gradient[dim - 2] * v[grid_dofs[i][dim - 1]];
        }
      return delta;
    }


    template class ElasticTool<2>;
    template class ElasticTool<3>;
  } // namespace wear
} // namespace surfin
