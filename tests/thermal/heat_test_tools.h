// A heat-conduction problem on a fixed triangle mesh for the thermal tests:
// linear triangles (the thesis' TRI3), implicit Euler, Newton with the
// exact tangent of thermal::heat_balance_cell and
// thermal::surface_heat_loss_face; boundaries held at a temperature or
// losing heat by convection and radiation.
#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <surfin/materials/phase_mixture.h>
#include <surfin/thermal/heat_balance.h>

#include <map>
#include <stdexcept>

namespace heat_test
{
  using namespace dealii;

  /// The thermal part of @p law for points of @p part (a body at rest).
  inline surfin::thermal::HeatBalanceMaterial
  caloric_material(const surfin::materials::PhaseMixture &law,
                   const surfin::materials::PartState    &part)
  {
    return [&law, part](const unsigned int,
                        const double theta,
                        const double old_theta,
                        const double dt) {
      return law.caloric_response(theta, old_theta, dt, part);
    };
  }

  class HeatProblem
  {
  public:
    /// @p material gives c_0, k_0 and r at a point.
    HeatProblem(Triangulation<2>                           &triangulation,
                const surfin::thermal::HeatBalanceMaterial &material)
        : fe(1)
        , mapping(FE_SimplexP<2>(1))
        , dof_handler(triangulation)
        , material(material)
    {
      dof_handler.distribute_dofs(fe);
      DynamicSparsityPattern dsp(dof_handler.n_dofs());
      DoFTools::make_sparsity_pattern(dof_handler, dsp);
      sparsity.copy_from(dsp);
      matrix.reinit(sparsity);
      temperature.reinit(dof_handler.n_dofs());
      old_temperature.reinit(dof_handler.n_dofs());
    }

    std::map<types::boundary_id, double> fixed_temperature;
    std::map<types::boundary_id, surfin::thermal::SurfaceHeatLoss> heat_loss;

    void
    initialize(const double theta)
    {
      temperature = theta;
      fixed_dofs.clear();
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              fixed_temperature.count(cell->face(f)->boundary_id()))
            {
              std::vector<types::global_dof_index> dofs(fe.n_dofs_per_face());
              cell->face(f)->get_dof_indices(dofs);
              for (const auto dof : dofs)
                fixed_dofs[dof] =
                  fixed_temperature.at(cell->face(f)->boundary_id());
            }
      update_constraints.clear();
      for (const auto &[dof, value] : fixed_dofs)
        {
          temperature[dof] = value;
          update_constraints.add_line(dof);
        }
      update_constraints.close();
    }

    /// Advances by @p dt: one implicit Euler step, or, where Newton fails,
    /// two halves from the same start (recursively, down to dt / 2^10).
    /// Returns the number of steps taken.
    unsigned int
    advance(const double dt, const unsigned int depth = 0)
    {
      const Vector<double> start = temperature;
      try
        {
          step(dt);
          return 1;
        }
      catch (const std::runtime_error &)
        {
          if (depth == 10)
            throw;
          temperature              = start;
          const unsigned int first = advance(0.5 * dt, depth + 1);
          return first + advance(0.5 * dt, depth + 1);
        }
    }

    /// One implicit Euler step of @p dt; returns the Newton iterations.
    unsigned int
    step(const double dt)
    {
      old_temperature = temperature;
      const QGaussSimplex<2>               quadrature(2);
      const QGauss<1>                      face_quadrature(2);
      FEValues<2>                          fe_values(mapping,
                            fe,
                            quadrature,
                            update_values | update_gradients |
                              update_JxW_values);
      FEFaceValues<2>                      face_values(mapping,
                                  fe,
                                  face_quadrature,
                                  update_values | update_JxW_values);
      const unsigned int                   n = fe.n_dofs_per_cell();
      std::vector<types::global_dof_index> dofs(n);
      std::vector<double>                  theta(n), old_theta(n);
      Vector<double>                       r_cell(n), rhs(dof_handler.n_dofs()),
        update(dof_handler.n_dofs());
      FullMatrix<double> K_cell(n, n);
      for (unsigned int iteration = 0; iteration < 50; ++iteration)
        {
          matrix = 0;
          rhs    = 0;
          for (const auto &cell : dof_handler.active_cell_iterators())
            {
              fe_values.reinit(cell);
              cell->get_dof_indices(dofs);
              for (unsigned int i = 0; i < n; ++i)
                {
                  theta[i]     = temperature[dofs[i]];
                  old_theta[i] = old_temperature[dofs[i]];
                }
              surfin::thermal::heat_balance_cell(
                fe_values, theta, old_theta, dt, material, r_cell, &K_cell);
              update_constraints.distribute_local_to_global(
                K_cell, r_cell, dofs, matrix, rhs);
              for (const auto f : cell->face_indices())
                if (cell->face(f)->at_boundary() &&
                    heat_loss.count(cell->face(f)->boundary_id()))
                  {
                    face_values.reinit(cell, f);
                    surfin::thermal::surface_heat_loss_face(
                      face_values,
                      theta,
                      heat_loss.at(cell->face(f)->boundary_id()),
                      r_cell,
                      &K_cell);
                    update_constraints.distribute_local_to_global(
                      K_cell, r_cell, dofs, matrix, rhs);
                  }
            }
          SparseDirectUMFPACK direct;
          direct.initialize(matrix);
          direct.vmult(update, rhs);
          update_constraints.distribute(update);
          temperature -= update;
          if (update.linfty_norm() < 1e-9)
            return iteration + 1;
        }
      throw std::runtime_error("heat problem: Newton did not converge");
    }

    FE_SimplexP<2> fe;
    MappingFE<2>   mapping;
    DoFHandler<2>  dof_handler;
    Vector<double> temperature, old_temperature;

  private:
    surfin::thermal::HeatBalanceMaterial      material;
    std::map<types::global_dof_index, double> fixed_dofs;
    AffineConstraints<double>                 update_constraints;
    SparsityPattern                           sparsity;
    SparseMatrix<double>                      matrix;
  };
} // namespace heat_test
