#include <surfin/solid/cell_geometry.h>

#include <cmath>

namespace surfin
{
  namespace solid
  {
    void
    CellGeometryTable::reinit(
      const dealii::FiniteElement<2>                 &fe,
      const dealii::Quadrature<2>                    &quadrature,
      const std::vector<dealii::Point<2>>            &vertices,
      const std::vector<std::array<unsigned int, 3>> &cells)
    {
      using namespace dealii;
      this->fe = &fe;
      n_dofs   = fe.n_dofs_per_cell();
      n_q      = quadrature.size();
      gradients.resize(cells.size() * n_q * n_dofs);
      jxw.resize(cells.size() * n_q);
      // Lagrange shape values and reference gradients do not depend on the
      // cell.
      values.resize(std::size_t(n_q) * n_dofs);
      std::vector<Tensor<1, 2>> reference_gradients(n_q * n_dofs);
      for (unsigned int q = 0; q < n_q; ++q)
        for (unsigned int i = 0; i < n_dofs; ++i)
          {
            values[q * n_dofs + i] = fe.shape_value(i, quadrature.point(q));
            reference_gradients[q * n_dofs + i] =
              fe.shape_grad(i, quadrature.point(q));
          }
      for (std::size_t cell_index = 0; cell_index < cells.size(); ++cell_index)
        {
          // The affine map x = v0 + (v1 - v0) xi + (v2 - v0) eta of the
          // straight-sided triangle: grad N = J^-T grad_ref N.
          const auto        &corners = cells[cell_index];
          const Point<2>    &v0      = vertices[corners[0]];
          const Tensor<1, 2> e1      = vertices[corners[1]] - v0;
          const Tensor<1, 2> e2      = vertices[corners[2]] - v0;
          const double       det_J   = e1[0] * e2[1] - e2[0] * e1[1];
          // J^-T = [[e2_y, -e1_y], [-e2_x, e1_x]] / det J.
          const double a = e2[1] / det_J, b = -e1[1] / det_J,
                       c = -e2[0] / det_J, d = e1[0] / det_J;
          for (unsigned int q = 0; q < n_q; ++q)
            {
              jxw[cell_index * n_q + q] =
                std::abs(det_J) * quadrature.weight(q);
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const Tensor<1, 2> &g = reference_gradients[q * n_dofs + i];
                  Tensor<1, 2>       &grad =
                    gradients[(cell_index * n_q + q) * n_dofs + i];
                  grad[0] = a * g[0] + b * g[1];
                  grad[1] = c * g[0] + d * g[1];
                }
            }
        }
    }


    CellGeometry
    CellGeometryTable::cell(const unsigned int active_cell_index) const
    {
      CellGeometry geometry;
      geometry.n_quadrature_points = n_q;
      geometry.fe                  = fe;
      geometry.n_dofs              = n_dofs;
      geometry.values              = values.data();
      const std::size_t c          = active_cell_index;
      geometry.gradients           = gradients.data() + c * n_q * n_dofs;
      geometry.jxw                 = jxw.data() + c * n_q;
      return geometry;
    }
  } // namespace solid
} // namespace surfin
