#pragma once

#include <deal.II/base/tensor.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/materials/solid_material.h>

#include <vector>

namespace surfin
{
  namespace solid
  {
    /**
     * The shape-function gradients of one Q1 cell that the F-bar element
     * needs: grad_phi[q][i] = dN_i/dX (a dim x dim tensor with one non-zero
     * row, the component of vector shape function i) at quadrature point q,
     * grad_phi_center[i] the same at the cell centre, and the weights JxW.
     * Filled from FEValues by the caller, so the element knows nothing of
     * the mesh.
     */
    template <int dim>
    struct FBarCellGradients
    {
      std::vector<std::vector<dealii::Tensor<2, dim>>> grad_phi;
      std::vector<dealii::Tensor<2, dim>>              grad_phi_center;
      std::vector<double>                              JxW;
      /// The displacement component of each dof: the only non-zero row of
      /// its gradients.
      std::vector<unsigned int> component;

      /// From the FEValues of a vector-valued Q1 element at the quadrature
      /// points (gradients and JxW) and at the centre (gradients).
      void
      fill(const dealii::FEValues<dim> &values,
           const dealii::FEValues<dim> &center);
    };

    /**
     * Total-Lagrangian F-bar element (de Souza Neto et al. 1996) for
     * finite-strain plasticity on quadrilaterals and hexahedra:
     *   F_bar = (J_0 / J)^(1/dim) F,
     * with J_0 = det F at the cell centre, so that the volume change seen
     * by the material is constant per cell and isochoric plastic flow does
     * not lock the bilinear (trilinear) element. In 2d, plane strain:
     * the in-plane block is modified (exponent 1/2) and F_bar_33 = 1.
     *
     * The residual is the variation of the stored energy in F_bar,
     *   r_i = int P(F_bar) : dF_bar/du_i dV,
     * which is P : dF_bar = dev(tau) : grad_x(v) + p div_x0(v) (tau the
     * Kirchhoff stress of F_bar, p = tr(tau)/dim, div_x0 at the centre): the
     * pressure tests only the centre divergence, as in B-bar. The tangent is
     * its exact derivative, dF_bar : A : dF_bar + P : d^2 F_bar, symmetric
     * for hyperelastic laws (tests/solid/fbar_tangent checks it against
     * finite differences).
     */
    template <int dim>
    class FBarElement
    {
    public:
      explicit FBarElement(const materials::SolidMaterial &material);

      /**
       * Residual @p residual (internal forces) and, if @p tangent is not
       * null, the tangent of a cell with nodal displacements @p u_cell,
       * quadrature-point histories @p old and the updated histories into
       * @p updated. Throws materials::ReturnMappingFailure or
       * std::domain_error (J <= 0) for a step that must be cut.
       */
      void
      cell_system(const FBarCellGradients<dim>               &gradients,
                  const dealii::Vector<double>               &u_cell,
                  const std::vector<materials::PlasticState> &old,
                  std::vector<materials::PlasticState>       &updated,
                  dealii::Vector<double>                     &residual,
                  dealii::FullMatrix<double>                 *tangent) const;

      /// F_bar at quadrature point @p q (3x3; plane strain in 2d).
      dealii::Tensor<2, 3>
      modified_deformation_gradient(const FBarCellGradients<dim> &gradients,
                                    const dealii::Vector<double> &u_cell,
                                    const unsigned int            q) const;

    private:
      const materials::SolidMaterial &material;
    };
  } // namespace solid
} // namespace surfin
