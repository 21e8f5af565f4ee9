#pragma once

// What the sheet cut-out and the elastic tool share: both are colorized
// hyper-rectangles (x = 0 / max are boundaries 0 / 1, y 2 / 3, z 4 / 5),
// graded away from the contact surface and periodic in x and z.

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/affine_constraints.h>

#include <algorithm>
#include <vector>

namespace surfin
{
  namespace wear
  {
    /// Element sizes along a length, from the contact surface (first) away
    /// from it: they grow by 20 % per element from @p first to at most
    /// @p last and are scaled to fill @p length exactly. The sheet and the
    /// elastic tool are graded alike.
    inline std::vector<double>
    graded_steps(const double length, const double first, const double last)
    {
      std::vector<double> steps;
      double              sum = 0.0, size = first;
      while (sum < length - 0.5 * size)
        {
          steps.push_back(size);
          sum += size;
          size = std::min(1.2 * size, last);
        }
      if (steps.empty())
        steps.push_back(length);
      sum = 0.0;
      for (const double s : steps)
        sum += s;
      for (double &s : steps)
        s *= length / sum;
      return steps;
    }

    /// Adds the periodicity of the faces x = 0 / max and (3d) z = 0 / max
    /// of a colorized hyper-rectangle to @p constraints.
    template <int dim>
    void
    make_x_z_periodicity_constraints(
      const dealii::DoFHandler<dim>     &dofs,
      dealii::AffineConstraints<double> &constraints)
    {
      std::vector<dealii::GridTools::PeriodicFacePair<
        typename dealii::DoFHandler<dim>::cell_iterator>>
        pairs;
      dealii::GridTools::collect_periodic_faces(dofs, 0, 1, 0, pairs);
      if (dim == 3)
        dealii::GridTools::collect_periodic_faces(dofs, 4, 5, dim - 1, pairs);
      dealii::DoFTools::make_periodicity_constraints<dim, dim>(pairs,
                                                               constraints);
    }
  } // namespace wear
} // namespace surfin
