#pragma once

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <surfin/wear/tool_surface.h>

#include <array>
#include <string>
#include <vector>

namespace surfin
{
  namespace wear
  {
    /// Which tool model a run uses (issue: (a) rigid, (b) deformable).
    struct ToolModelParameters
    {
      /// "rigid" or "elastic".
      std::string  model                   = "rigid";
      double       youngs_modulus          = 210000.0;
      double       poisson_ratio           = 0.3;
      double       depth_factor            = 1.0;
      double       coupling_tolerance      = 1e-6;
      unsigned int max_coupling_iterations = 30;

      bool
      elastic() const
      {
        return model == "elastic";
      }

      /// Declares "model" and the subsection "elastic body" in the current
      /// subsection (the driver's "tool").
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      /// Throws InputError for E <= 0, nu outside (-1, 0.5), a depth <= 0.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };


    /**
     * The deformable tool (b): a linear elastic body of length 3 lambda
     * and width lambda_lat, periodic in x and z, and of depth depth_factor *
     * lambda under the tool surface, fixed at its bottom. It is periodic in
     * x too because the periodic sheet covers it whole: held ends would
     * take the friction force in a boundary layer right under the sheet. Its
     * top vertices are the nodes of the tool surface's wear grid, so that the
     * contact forces deposited on the grid with the grid's (bilinear) weights
     * are exactly the consistent nodal loads of its top faces; below, the
     * element layers grow by 20 % to 3 l_e.
     *
     * The contact sees the tool surface h_0 - w + delta: delta, the elastic
     * deflection of the surface at the grid nodes, delta = v_y - grad h . v_xz
     * (the height of the displaced surface at the same x, to first order in
     * v), interpolated C1 like the wear. The tool's strains stay below 1e-3
     * at the contact pressures of the study (t_ext / E ~ 1e-3), so linear
     * elasticity is the (3.24) energy of the thesis' tool to that order, and
     * its stiffness matrix is factorised once per tool geometry.
     */
    template <int dim>
    class ElasticTool
    {
    public:
      ElasticTool(const ToolSurface<dim>    &surface,
                  const ToolModelParameters &parameters,
                  const double               element_size);

      /// The deflection delta at each grid node of the surface under the
      /// forces on the tool @p nodal_forces[c][i] (component c, grid node
      /// i).
      std::vector<double>
      deflection(
        const std::array<std::vector<double>, dim> &nodal_forces) const;

      /// The geometry update (3.3) of the body: its top follows the worn
      /// surface, the interior vertices move with it in proportion to their
      /// height above the bottom; the stiffness is factorised again.
      void
      update_geometry();

      unsigned int
      n_cells() const
      {
        return triangulation.n_active_cells();
      }

    private:
      const ToolSurface<dim>   &surface;
      const ToolModelParameters parameters;
      const double              depth;

      dealii::Triangulation<dim>        triangulation;
      dealii::FESystem<dim>             fe;
      dealii::DoFHandler<dim>           dof_handler;
      dealii::AffineConstraints<double> constraints;
      dealii::SparsityPattern           sparsity_pattern;
      dealii::SparseMatrix<double>      stiffness;
      dealii::SparseDirectUMFPACK       factors;

      /// The position of every vertex in the flat block (top at y = 0), by
      /// vertex index; update_geometry() maps it onto the worn surface.
      std::vector<dealii::Point<dim>> initial_vertices;
      /// The dofs of the top vertex of each grid node.
      std::vector<std::array<dealii::types::global_dof_index, dim>> grid_dofs;

      void
      assemble_and_factorize();
    };
  } // namespace wear
} // namespace surfin
