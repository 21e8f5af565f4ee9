#pragma once

#include <deal.II/base/quadrature.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/materials/solid_material.h>
#include <surfin/solid/cell_geometry.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace surfin
{
  namespace solid
  {
    /// The element formulations of section 4.1.
    enum class ElementType
    {
      /// Linear displacement triangle (P1).
      tri3,
      /// Quadratic displacement triangle (P2), section 4.1.1.
      tri6,
      /// Linear u-phi triangle with polynomial pressure projection, 4.1.2.
      p1p1
    };

    ElementType
    element_type_from_name(const std::string &name);
    std::string
    element_type_name(const ElementType type);

    /**
     * The three-point rule of degree 2 on the reference triangle (points at
     * (1/6, 1/6), (2/3, 1/6), (1/6, 2/3)), used for all elements, section
     * 4.1. deal.II 9.4's QGaussSimplex<2>(2) has four points, not three.
     */
    dealii::Quadrature<2>
    three_point_triangle_rule();

    /// A step that cannot be completed (divergence, J <= 0, NaN, ...); the
    /// time stepping cuts dt and retries from the last good state.
    class StepFailure : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /**
     * History of one quadrature point: the deformation gradient F_n of B_n
     * with respect to B_0 (3x3; plane strain). For P1P1 it is the modified
     * F~_n of (4.5): the element then works with F = Delta F . F~_n, so that
     * the volume follows the smooth nodal phi and the oscillating
     * volumetric part of the displacement-based F is discarded every step
     * (section 4.1.2). J_n = det F_n gives the push forward (2.19)-(2.21).
     * The plastic history (F_p, eps_p) of section 4.4 belongs to the F the
     * stress is evaluated at (F~ for P1P1).
     */
    struct QuadratureHistory
    {
      dealii::Tensor<2, 3>    F_history = dealii::unit_symmetric_tensor<3>();
      materials::PlasticState plastic;
    };

    /// What an element needs besides its geometry and unknowns.
    struct ElementSettings
    {
      ElementType              type = ElementType::tri3;
      materials::SolidMaterial material{materials::SolidMaterialParameters()};
      /// alpha_s^phi / G of (4.7) (P1P1 only).
      double               stabilisation_over_shear = 0.0;
      double               density                  = 0.0;
      bool                 inertia                  = false;
      dealii::Tensor<1, 2> body_force;
    };

    /// Per-cell quantities for output, volume weighted over the quadrature
    /// points in the current configuration.
    struct CellResults
    {
      double pressure  = 0.0;
      double J         = 0.0;
      double von_mises = 0.0;
      /// Equivalent plastic strain eps_p (0 for hyperelastic materials).
      double plastic_strain = 0.0;
      /// ||dev M||, the driving stress of the plastic flow (figure 4.30).
      /// For an isotropic elastic law the Mandel stress M = F_e^T tau
      /// F_e^{-T} is similar to the Kirchhoff stress tau = J sigma, so
      /// ||dev M|| = ||dev tau|| = J ||dev sigma|| (also for hyperelastic
      /// materials, where it is that of tau).
      double deviatoric_mandel = 0.0;
    };

    /**
     * Element residual and tangent of the updated-Lagrangian formulation
     * (2.13)-(2.24) on B_n. With G_A = F_n^T . grad_{X_n} N_A (the referential
     * gradient, (2.20)) and dV_0 = J_n^{-1} dV_n (2.19), the integrals take the
     * total-Lagrangian form on the current mesh; F = F_n + sum_A d_A (x) G_A
     * where d are the unknowns measured from the mesh configuration.
     * For P1P1 the modified F~ = (phi/J)^{1/3} F of (4.4) enters the stress,
     * the constraint (4.3) is stabilised by the projection (4.7)-(4.16) and
     * the tangent is (4.17)-(4.21).
     */
    class ElementKernel
    {
    public:
      explicit ElementKernel(const ElementSettings &settings);

      /**
       * @p geometry is that of the cell; @p d, @p d_old and
       * @p velocity are the local dof values of the unknowns now, at t_n
       * and of the velocity at t_n. Fills @p residual and, if @p tangent is
       * not null, @p tangent. Throws StepFailure where J <= 0.
       */
      void
      assemble(const CellGeometry                                  &geometry,
               const std::vector<QuadratureHistory>::const_iterator history,
               const dealii::Vector<double>                        &d,
               const dealii::Vector<double>                        &d_old,
               const dealii::Vector<double>                        &velocity,
               const double                                         dt,
               dealii::Vector<double>                              &residual,
               dealii::FullMatrix<double> *tangent) const;

      /// The history at the end of a converged step, one per quadrature point.
      void
      updated_history(
        const CellGeometry                                  &geometry,
        const std::vector<QuadratureHistory>::const_iterator history,
        const dealii::Vector<double>                        &d,
        std::vector<QuadratureHistory>::iterator             updated) const;

      /// Pressure, J, von Mises stress and plastic strain of the cell.
      CellResults
      cell_results(const CellGeometry &geometry,
                   const std::vector<QuadratureHistory>::const_iterator history,
                   const dealii::Vector<double> &d) const;

      /**
       * The in-plane Cauchy stress at the centre of a cell, to which the
       * contact domain method couples its multipliers (4.39), (4.40), and
       * its derivatives with respect to the corner unknowns. As the thesis
       * does (section 4.2.3, remark): the incremental deformation of the
       * corners' linear interpolation (TRI6: the corners only) with the
       * history of the first quadrature point; P1P1: F~ of (4.4) with the
       * mean phi of the corners. @p X are the corner placements on B_n,
       * @p du their incremental displacements, @p phi their phi (P1P1 only).
       * @p d_sigma, if not null, receives d sigma / d(unknown c of corner a)
       * in (*d_sigma)[a][c], c = 0, 1 displacement, c = 2 phi (0 for other
       * elements). Throws StepFailure where J <= 0 or the return map fails.
       */
      void
      centre_stress(const std::array<dealii::Point<2>, 3>     &X,
                    const QuadratureHistory                   &history,
                    const std::array<dealii::Tensor<1, 2>, 3> &du,
                    const std::array<double, 3>               &phi,
                    dealii::SymmetricTensor<2, 2>             &sigma,
                    std::array<std::array<dealii::SymmetricTensor<2, 2>, 3>, 3>
                      *d_sigma) const;

      const ElementSettings &
      settings() const
      {
        return settings_;
      }

    private:
      ElementSettings settings_;

      /// The most dofs of a cell (TRI6: six nodes with two components).
      static constexpr unsigned int max_dofs_per_cell = 12;

      /// Deformation at one quadrature point.
      struct PointKinematics
      {
        dealii::Tensor<2, 3> F;
        double               J;
        double               phi;
        double               dV0;
        /// G_A of the displacement dofs (unused entries for phi dofs).
        std::array<dealii::Tensor<1, 2>, max_dofs_per_cell> G;
      };

      void
      kinematics(const CellGeometry           &geometry,
                 const unsigned int            q,
                 const QuadratureHistory      &history,
                 const dealii::Vector<double> &d,
                 PointKinematics              &k) const;

      /// The deformation the material sees: F, or F~ of (4.4) for P1P1.
      dealii::Tensor<2, 3>
      material_deformation(const PointKinematics &k) const;

      /// The material's stress (and tangent, and updated history) at the
      /// material deformation @p F; a failed return map is a StepFailure.
      void
      material_stress(const dealii::Tensor<2, 3> &F,
                      const QuadratureHistory    &history,
                      dealii::Tensor<2, 3>       &P,
                      dealii::Tensor<4, 3>       *A,
                      materials::PlasticState    *updated) const;
    };
  } // namespace solid
} // namespace surfin
