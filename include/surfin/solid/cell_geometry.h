#ifndef surfin_solid_cell_geometry_h
#define surfin_solid_cell_geometry_h

#include <deal.II/base/quadrature.h>
#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe.h>

#include <array>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /**
     * Shape values, shape gradients and JxW of one cell at its quadrature
     * points: the part of dealii::FEValues the element kernel reads, under
     * the same names. A view into a CellGeometryTable.
     */
    class CellGeometry
    {
    public:
      unsigned int n_quadrature_points = 0;

      const dealii::FiniteElement<2> &
      get_fe() const
      {
        return *fe;
      }
      double
      shape_value(const unsigned int i, const unsigned int q) const
      {
        return values[q * n_dofs + i];
      }
      const dealii::Tensor<1, 2> &
      shape_grad(const unsigned int i, const unsigned int q) const
      {
        return gradients[q * n_dofs + i];
      }
      double
      JxW(const unsigned int q) const
      {
        return jxw[q];
      }

    private:
      friend class CellGeometryTable;
      const dealii::FiniteElement<2> *fe        = nullptr;
      unsigned int                    n_dofs    = 0;
      const double                   *values    = nullptr;
      const dealii::Tensor<1, 2>     *gradients = nullptr;
      const double                   *jxw       = nullptr;
    };


    /**
     * CellGeometry of every cell of a mesh. The updated-Lagrangian solver
     * integrates on the mesh of the step's start B_n, which stays fixed
     * through the step's Newton iterations, the history update and the
     * output, so the table is evaluated once per mesh configuration
     * instead of in every pass over the cells. The cells are straight-sided
     * triangles (also for TRI6, whose mid-edge nodes sit on the straight
     * edges after each remesh), so the map from the reference triangle is
     * affine and the gradients come from the three vertices directly; that
     * is what FEValues with the linear simplex mapping computes (test
     * solid/element_tangent), at a fraction of its cost: deal.II 9.4's
     * simplex mapping is general, not specialised to affine triangles (in a
     * profile of the 32x32 P1P1 block the table fell from 2.4 % of the run
     * to below 0.4 %).
     */
    class CellGeometryTable
    {
    public:
      /// Evaluate @p fe on the straight-sided triangles @p cells, whose
      /// corners are indices into @p vertices (for a deal.II mesh: cell k is
      /// the active cell k, listing its vertices in deal.II's order).
      void
      reinit(const dealii::FiniteElement<2>                 &fe,
             const dealii::Quadrature<2>                    &quadrature,
             const std::vector<dealii::Point<2>>            &vertices,
             const std::vector<std::array<unsigned int, 3>> &cells);

      /// The geometry of the cell with this active cell index.
      CellGeometry
      cell(const unsigned int active_cell_index) const;

    private:
      const dealii::FiniteElement<2>   *fe     = nullptr;
      unsigned int                      n_dofs = 0;
      unsigned int                      n_q    = 0;
      std::vector<double>               values; // [q][i], the same on all cells
      std::vector<dealii::Tensor<1, 2>> gradients; // [cell][q][i]
      std::vector<double>               jxw;       // [cell][q]
    };
  } // namespace solid
} // namespace surfin

#endif
