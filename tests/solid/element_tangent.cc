// The element tangent of TRI3, TRI6 and P1P1 (updated Lagrangian on B_n with
// a non-trivial history F_n, inertia on) equals the central finite
// difference of the element residual, and the residual vanishes in the
// stress-free state (the cell geometry, computed from the vertices, is first
// compared with FEValues); for Neo-Hooke and for J2 plasticity in plastic flow
// from a plastic history (F_p, eps_p).
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>

#include <surfin/solid/element_kernel.h>

#include "tangent_test_material.h"

#include <cmath>
#include <iostream>
#include <memory>

using namespace dealii;
using namespace surfin::solid;

namespace
{
  void
  check(const ElementType type, const bool plastic)
  {
    Triangulation<2>            tria;
    const std::vector<Point<2>> vertices = {Point<2>(0.1, 0.0),
                                            Point<2>(1.2, 0.2),
                                            Point<2>(0.3, 0.9)};
    std::vector<CellData<2>>    cells(1, CellData<2>(3));
    cells[0].vertices = {0, 1, 2};
    tria.create_triangulation(vertices, cells, SubCellData());

    std::unique_ptr<FESystem<2>> fe;
    if (type == ElementType::tri3)
      fe = std::make_unique<FESystem<2>>(FE_SimplexP<2>(1), 2);
    else if (type == ElementType::tri6)
      fe = std::make_unique<FESystem<2>>(FE_SimplexP<2>(2), 2);
    else
      fe = std::make_unique<FESystem<2>>(FE_SimplexP<2>(1),
                                         2,
                                         FE_SimplexP<2>(1),
                                         1);
    DoFHandler<2> dof_handler(tria);
    dof_handler.distribute_dofs(*fe);
    surfin::solid::CellGeometryTable geometry_table;
    const auto                       cell = tria.begin_active();
    geometry_table.reinit(
      *fe,
      three_point_triangle_rule(),
      tria.get_vertices(),
      {{cell->vertex_index(0), cell->vertex_index(1), cell->vertex_index(2)}});
    const auto geometry = geometry_table.cell(0);

    // The table's shape values, gradients and JxW from the affine map are
    // those of FEValues with the linear simplex mapping.
    MappingFE<2> mapping(FE_SimplexP<2>(1));
    FEValues<2>  fe_values(mapping,
                          *fe,
                          three_point_triangle_rule(),
                          update_values | update_gradients | update_JxW_values);
    fe_values.reinit(dof_handler.begin_active());
    double geometry_error = 0;
    for (unsigned int q = 0; q < 3; ++q)
      {
        geometry_error = std::max(geometry_error,
                                  std::abs(geometry.JxW(q) - fe_values.JxW(q)));
        for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
          geometry_error = std::max(
            {geometry_error,
             std::abs(geometry.shape_value(i, q) - fe_values.shape_value(i, q)),
             (geometry.shape_grad(i, q) - fe_values.shape_grad(i, q)).norm()});
      }
    std::cout << element_type_name(type)
              << ": cell geometry equals FEValues to 1e-13: "
              << (geometry_error < 1e-13 ? "yes" : "no") << std::endl;

    ElementSettings settings;
    settings.type       = type;
    const auto material = test_tools::tangent_test_material(plastic);
    settings.material   = surfin::materials::SolidMaterial(material);
    settings.stabilisation_over_shear = 50.1 / 3.2296;
    settings.density                  = 1e-3;
    settings.inertia                  = true;
    settings.body_force[1]            = -9.81e-3;
    const ElementKernel kernel(settings);

    // A history as after some deformation: F_n with shear and compression;
    // for P1P1 the history F~_n has the out-of-plane part of a modified F.
    std::vector<QuadratureHistory> history(3);
    for (unsigned int q = 0; q < 3; ++q)
      {
        Tensor<2, 3> F_n;
        F_n[0][0] = 1.05 + 0.01 * q, F_n[0][1] = 0.2, F_n[1][0] = -0.03,
        F_n[1][1] = 0.93, F_n[2][2] = 1.0;
        history[q].F_history = type == ElementType::p1p1
                                 ? std::cbrt(0.98 / determinant(F_n)) * F_n
                                 : F_n;
        if (plastic)
          {
            // An isochoric plastic history.
            Tensor<2, 3> &F_p = history[q].plastic.F_p;
            F_p[0][0] = 1.02, F_p[0][1] = 0.03 * q, F_p[1][1] = 1 / 1.02;
            history[q].plastic.eps_p = 0.05;
          }
      }

    const unsigned int n = fe->n_dofs_per_cell();
    Vector<double>     d(n), d_old(n), v(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        const bool is_phi = fe->system_to_component_index(i).first == 2;
        d[i]     = is_phi ? 0.97 + 0.01 * i : 0.02 * std::sin(1.7 * i + 0.3);
        d_old[i] = is_phi ? 0.0 : 0.01 * std::cos(0.9 * i);
        v[i]     = is_phi ? 0.0 : 0.1 * std::sin(0.4 * i);
      }
    const double dt = 0.1;

    FullMatrix<double> K(n, n);
    Vector<double>     r(n), r_plus(n), r_minus(n);
    kernel.assemble(geometry, history.cbegin(), d, d_old, v, dt, r, &K);

    const double h         = 1e-6;
    double       max_error = 0, max_entry = 0;
    for (unsigned int j = 0; j < n; ++j)
      {
        Vector<double> d_plus = d, d_minus = d;
        d_plus[j] += h;
        d_minus[j] -= h;
        kernel.assemble(
          geometry, history.cbegin(), d_plus, d_old, v, dt, r_plus, nullptr);
        kernel.assemble(
          geometry, history.cbegin(), d_minus, d_old, v, dt, r_minus, nullptr);
        for (unsigned int i = 0; i < n; ++i)
          {
            const double fd = (r_plus[i] - r_minus[i]) / (2 * h);
            max_error       = std::max(max_error, std::abs(fd - K(i, j)));
            max_entry       = std::max(max_entry, std::abs(K(i, j)));
          }
      }
    const std::string name =
      element_type_name(type) + (plastic ? " J2 plasticity" : " Neo-Hooke");
    std::cout << name << ": " << n
              << " dofs, tangent = finite difference to 1e-6 relative: "
              << (max_error <= 1e-6 * max_entry ? "yes" : "no") << std::endl;
    if (plastic)
      {
        // The return map acted at every quadrature point: eps_p grew beyond
        // the history's 0.05 (else the check above saw the elastic tangent).
        std::vector<QuadratureHistory> updated(3);
        kernel.updated_history(geometry, history.cbegin(), d, updated.begin());
        unsigned int n_flowing = 0;
        for (const auto &point : updated)
          n_flowing += point.plastic.eps_p > 0.05 + 1e-6 ? 1 : 0;
        std::cout << name
                  << ": quadrature points in plastic flow: " << n_flowing
                  << " of 3" << std::endl;
      }

    // Stress free: no history, no displacement, phi = 1, no loads.
    settings.inertia    = false;
    settings.body_force = 0;
    const ElementKernel            free_kernel(settings);
    std::vector<QuadratureHistory> fresh(3);
    Vector<double>                 zero(n);
    for (unsigned int i = 0; i < n; ++i)
      if (fe->system_to_component_index(i).first == 2)
        zero[i] = 1.0;
    free_kernel.assemble(
      geometry, fresh.cbegin(), zero, zero, zero, dt, r, nullptr);
    std::cout << name << ": residual of the stress-free state = 0: "
              << (r.linfty_norm() < 1e-12 ? "yes" : "no") << std::endl;
  }
} // namespace

int
main()
{
  try
    {
      for (const bool plastic : {false, true})
        {
          check(ElementType::tri3, plastic);
          check(ElementType::tri6, plastic);
          check(ElementType::p1p1, plastic);
        }
    }
  catch (const std::exception &exception)
    {
      std::cerr << exception.what() << std::endl;
      return 1;
    }
  return 0;
}
