// An independent discretisation of the highly constrained rubber block
// (thesis 4.1.3.1), for reference values of the PFEM tests: plain deal.II,
// none of surfin's library. Quadrilaterals with the inf-sup stable mixed
// element Q2-P1disc (biquadratic displacements, discontinuous linear
// pressure), total Lagrangian, the same compressible Neo-Hooke law as
// materials::NeoHooke,
//   psi = lambda/2 ln^2 J + mu/2 (F:F - 3) - mu ln J,
// in the perturbed-Lagrangian form
//   Pi(u, p) = int [ mu/2 (F:F - 3) - mu ln J + p ln J - p^2 / (2 lambda) ],
// whose stationary pressure p = lambda ln J gives psi back, so that the
// element does not lock as lambda / mu = 5e4. Residual and exact tangent in
// closed form. Load steps with Newton and step halving when an iterate
// inverts an element or Newton fails.
#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_dgp.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace mixed_reference
{
  using namespace dealii;

  /// The block [0, 2] x [0, 1] mm: u_x = 0 left and right, bottom clamped,
  /// u_y prescribed on the top for x <= 1 (frictionless indenter).
  struct BlockScene
  {
    double bulk_modulus  = 1e5;
    double shear_modulus = 2.0;
    double load_end      = 1.0;
    double final_uy      = -0.2;
  };

  class MixedQuadrilateralBlock
  {
  public:
    MixedQuadrilateralBlock(const unsigned int rows, const BlockScene &scene)
        : scene(scene)
        , fe(FE_Q<2>(2), 2, FE_DGP<2>(1), 1)
        , dof_handler(triangulation)
        , quadrature(3)
    {
      GridGenerator::subdivided_hyper_rectangle(
        triangulation, {2 * rows, rows}, Point<2>(0, 0), Point<2>(2, 1), true);
      dof_handler.distribute_dofs(fe);
      solution.reinit(dof_handler.n_dofs());
      find_constrained_dofs();
      DynamicSparsityPattern pattern(dof_handler.n_dofs());
      DoFTools::make_sparsity_pattern(dof_handler, pattern);
      sparsity.copy_from(pattern);
      matrix.reinit(sparsity);
    }

    /**
     * Drive the indenter to the loads @p uy (ascending magnitudes) in steps
     * of at most @p step, halved where a step fails and doubled again after
     * a success; returns the reaction force on the indenter (N/mm, positive
     * pushing down) at each load reached. Stops early where the step falls
     * below 1e-5 mm (an element inverts at the indenter corner).
     */
    std::vector<double>
    forces_at(const std::vector<double> &uy, const double step)
    {
      std::vector<double> forces;
      double              increment = step;
      for (const double target : uy)
        {
          while (std::abs(reached - target) > 1e-12)
            {
              const double next =
                reached - std::min(increment, std::abs(target - reached));
              const Vector<double> good = solution;
              if (solve_load(next))
                {
                  reached   = next;
                  increment = std::min(2 * increment, step);
                }
              else
                {
                  solution = good;
                  increment /= 2;
                  if (increment < 1e-5)
                    return forces;
                }
            }
          forces.push_back(-reaction);
        }
      return forces;
    }

    /// The indenter displacement reached (negative).
    double reached = 0;

  private:
    BlockScene           scene;
    Triangulation<2>     triangulation;
    FESystem<2>          fe;
    DoFHandler<2>        dof_handler;
    QGauss<2>            quadrature;
    SparsityPattern      sparsity;
    SparseMatrix<double> matrix;
    Vector<double>       solution, rhs, internal_forces;
    /// Fixed dofs (value 0) and the vertical dofs under the indenter.
    std::vector<types::global_dof_index> fixed_dofs, loaded_dofs;
    double                               reaction = 0;

    void
    find_constrained_dofs()
    {
      // The positions of the Q2 nodes of each cell.
      const Quadrature<2> nodes(fe.base_element(0).get_unit_support_points());
      FEValues<2>         node_values(fe, nodes, update_quadrature_points);
      std::vector<types::global_dof_index>    dofs(fe.n_dofs_per_cell());
      std::map<types::global_dof_index, bool> fixed, loaded;
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          node_values.reinit(cell);
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < nodes.size(); ++i)
            {
              const Point<2> &x  = node_values.quadrature_point(i);
              const auto      ux = dofs[fe.component_to_system_index(0, i)];
              const auto      uy = dofs[fe.component_to_system_index(1, i)];
              if (std::abs(x[0]) < 1e-12 || std::abs(x[0] - 2) < 1e-12 ||
                  std::abs(x[1]) < 1e-12)
                fixed[ux] = true;
              if (std::abs(x[1]) < 1e-12)
                fixed[uy] = true;
              else if (std::abs(x[1] - 1) < 1e-12 &&
                       x[0] <= scene.load_end + 1e-12)
                loaded[uy] = true;
            }
        }
      for (const auto &[dof, flag] : fixed)
        fixed_dofs.push_back(dof);
      for (const auto &[dof, flag] : loaded)
        loaded_dofs.push_back(dof);
    }

    /// Newton for the indenter at @p uy from the present solution; false
    /// if an iterate inverts an element or Newton does not converge.
    bool
    solve_load(const double uy)
    {
      double first_norm = 0;
      for (unsigned int iteration = 0; iteration < 20; ++iteration)
        {
          AffineConstraints<double> constraints;
          for (const auto dof : fixed_dofs)
            {
              constraints.add_line(dof);
              constraints.set_inhomogeneity(dof, -solution[dof]);
            }
          for (const auto dof : loaded_dofs)
            {
              constraints.add_line(dof);
              constraints.set_inhomogeneity(dof, uy - solution[dof]);
            }
          constraints.close();
          if (!assemble(constraints))
            return false;
          double norm = 0;
          for (types::global_dof_index i = 0; i < rhs.size(); ++i)
            if (!constraints.is_constrained(i))
              norm += rhs[i] * rhs[i];
          norm           = std::sqrt(norm);
          double missing = 0;
          for (const auto dof : loaded_dofs)
            missing = std::max(missing, std::abs(uy - solution[dof]));
          if (iteration == 0)
            first_norm = std::max(norm, 1e-30);
          if (missing < 1e-14 && (norm < 1e-9 * first_norm || norm < 1e-11))
            {
              reaction = 0;
              for (const auto dof : loaded_dofs)
                reaction += internal_forces[dof];
              return true;
            }
          SparseDirectUMFPACK direct;
          direct.initialize(matrix);
          Vector<double> update(rhs.size());
          direct.vmult(update, rhs);
          constraints.distribute(update);
          solution += update;
          for (const double value : solution)
            if (!std::isfinite(value))
              return false;
        }
      return false;
    }

    /**
     * Tangent, -gradient of Pi and the internal forces; false where J <= 0.
     * With P = mu (F - F^-T) + p F^-T, the residuals are int P : grad N_i
     * and int (ln J - p / lambda) M_i, and the tangent blocks
     *   K_uu = int grad N_i : A : grad N_j,
     *          A_iJkL = mu d_ik d_JL + (mu - p) F^-1_Jk F^-1_Li,
     *   K_up = int grad N_i : F^-T M_j = K_pu^T,  K_pp = -int M_i M_j / lambda.
     */
    bool
    assemble(const AffineConstraints<double> &constraints)
    {
      const double mu     = scene.shear_modulus;
      const double lambda = scene.bulk_modulus - 2.0 / 3.0 * mu;

      matrix = 0;
      rhs.reinit(dof_handler.n_dofs());
      internal_forces.reinit(dof_handler.n_dofs());
      FEValues<2> fe_values(
        fe, quadrature, update_values | update_gradients | update_JxW_values);
      const FEValuesExtractors::Vector     displacement(0);
      const FEValuesExtractors::Scalar     pressure(2);
      const unsigned int                   n = fe.n_dofs_per_cell();
      std::vector<types::global_dof_index> dofs(n);
      FullMatrix<double>                   cell_matrix(n, n);
      Vector<double>                       cell_residual(n);
      std::vector<Tensor<2, 2>>            grad_u(quadrature.size());
      std::vector<double>                  p(quadrature.size());
      std::vector<Tensor<2, 2>>            grad_N(n);
      std::vector<double>                  M(n);
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell->get_dof_indices(dofs);
          fe_values[displacement].get_function_gradients(solution, grad_u);
          fe_values[pressure].get_function_values(solution, p);
          cell_matrix   = 0;
          cell_residual = 0;
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              const Tensor<2, 2> F = unit_symmetric_tensor<2>() + grad_u[q];
              const double       J = determinant(F);
              if (!(J > 0))
                return false;
              const Tensor<2, 2> F_inv   = invert(F);
              const Tensor<2, 2> F_inv_T = transpose(F_inv);
              const Tensor<2, 2> P       = mu * (F - F_inv_T) + p[q] * F_inv_T;
              const double       g       = std::log(J) - p[q] / lambda;
              const double       JxW     = fe_values.JxW(q);
              for (unsigned int i = 0; i < n; ++i)
                {
                  grad_N[i] = fe_values[displacement].gradient(i, q);
                  M[i]      = fe_values[pressure].value(i, q);
                  cell_residual[i] +=
                    (scalar_product(P, grad_N[i]) + g * M[i]) * JxW;
                }
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  {
                    // grad N_i : A : grad N_j
                    const double uu =
                      mu * scalar_product(grad_N[i], grad_N[j]) +
                      (mu - p[q]) *
                        scalar_product(grad_N[i],
                                       transpose(F_inv * grad_N[j] * F_inv));
                    const double up =
                      scalar_product(grad_N[i], F_inv_T) * M[j] +
                      M[i] * scalar_product(F_inv_T, grad_N[j]);
                    cell_matrix(i, j) += (uu + up - M[i] * M[j] / lambda) * JxW;
                  }
            }
          for (unsigned int i = 0; i < n; ++i)
            internal_forces[dofs[i]] += cell_residual[i];
          cell_residual *= -1;
          constraints.distribute_local_to_global(
            cell_matrix, cell_residual, dofs, matrix, rhs);
        }
      return true;
    }
  };
} // namespace mixed_reference
