// The monolithic u-theta TRI3 element of the melt/solid mixture (and its
// u-phi-theta variant):
// - its tangent (all four blocks: K^uu with inertia, K^u theta, K^theta u
//   and K^theta theta) against central finite differences of its residual,
//   updated Lagrangian on B_n with a non-trivial F_n and viscous history,
//   for a warm solid plate cell and for a stream cell in the melt range,
//   also for the u-phi-theta element (the chain rule through F~ and the
//   phi rows);
// - states with a known answer: a plate cell expanded freely by its
//   thermal stretch J_thm^(1/3) at a uniform temperature (in all three
//   directions: the history carries the out-of-plane stretch) has no nodal
//   forces, nor has the u-phi-theta element with phi = 1 at the
//   stress-free volume of a plate and of a solidified stream cell (phi is
//   the volume relative to the stress-free one), and a cell heated
//   adiabatically by r_ext at a uniform temperature has no thermal residual
//   when theta - theta_n = r_ext dt / c_0 (the energy balance (2.5) without
//   conduction);
// - the history re-referenced to its elastic state b_e = F C_v^-1 F^T
//   (elastic_reference()) gives the same residual at a uniform temperature:
//   to round-off in the solid, and in the melt up to the det C_v = 1
//   projection of the viscous update.
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>

#include <surfin/solid/element_kernel.h>
#include <surfin/solid/thermo_mechanical_element.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <tuple>

using namespace dealii;
using namespace surfin::solid;
using surfin::materials::PartState;

namespace
{
  struct Cell
  {
    Triangulation<2>  tria;
    FESystem<2>       fe;
    CellGeometryTable table;

    /// Components u_x, u_y, theta, and phi if @p mixed.
    explicit Cell(const bool mixed = false)
        : fe(FE_SimplexP<2>(1), 2, FE_SimplexP<2>(1), mixed ? 2 : 1)
    {
      const std::vector<Point<2>> vertices = {Point<2>(0.0, 0.0),
                                              Point<2>(0.03, 0.004),
                                              Point<2>(0.008, 0.025)};
      std::vector<CellData<2>>    cells(1, CellData<2>(3));
      cells[0].vertices = {0, 1, 2};
      tria.create_triangulation(vertices, cells, SubCellData());
      table.reinit(fe, three_point_triangle_rule(), vertices, {{0, 1, 2}});
    }
  };

  /// @p settings for the u-phi-theta element, with the melt's
  /// stabilisation 0.1 K / G (nu = 0.26) and weight K = 1389 MPa.
  ThermoMechanicalSettings
  u_phi_theta(ThermoMechanicalSettings settings)
  {
    settings.mixed                    = true;
    settings.stabilisation_over_shear = 0.175;
    settings.phi_weight               = 1389.0;
    return settings;
  }

  void
  check_tangent(const char                                 *name,
                const ThermoMechanicalElement              &element,
                const Cell                                 &cell,
                const PartState                            &part,
                const std::vector<ThermoMechanicalHistory> &history,
                const std::array<double, 3>                &theta,
                const std::array<double, 3>                &old_theta)
  {
    const auto         geometry = cell.table.cell(0);
    const unsigned int n        = cell.fe.n_dofs_per_cell();
    Vector<double>     d(n), d_old(n), v(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        const auto [c, node] = cell.fe.system_to_component_index(i);
        if (c == 2)
          {
            d[i]     = theta[node];
            d_old[i] = old_theta[node];
          }
        else if (c == 3)
          d[i] = 0.99 + 0.02 * std::sin(2.3 * i);
        else
          {
            d[i]     = 4e-4 * std::sin(1.7 * i + 0.3);
            d_old[i] = 1e-4 * std::cos(0.9 * i);
            v[i]     = 0.05 * std::sin(0.4 * i);
          }
      }
    const double       dt = 1e-3, r_ext = 20.0;
    FullMatrix<double> K(n, n);
    Vector<double>     r(n), r_plus(n), r_minus(n);
    element.assemble(
      geometry, history.cbegin(), part, d, d_old, v, dt, r_ext, r, &K);
    double error = 0.0, scale = 0.0;
    for (unsigned int j = 0; j < n; ++j)
      {
        const unsigned int c      = cell.fe.system_to_component_index(j).first;
        const double       h      = c == 2 ? 1e-4 : c == 3 ? 1e-7 : 1e-9;
        Vector<double>     d_plus = d, d_minus = d;
        d_plus[j] += h;
        d_minus[j] -= h;
        element.assemble(geometry,
                         history.cbegin(),
                         part,
                         d_plus,
                         d_old,
                         v,
                         dt,
                         r_ext,
                         r_plus,
                         nullptr);
        element.assemble(geometry,
                         history.cbegin(),
                         part,
                         d_minus,
                         d_old,
                         v,
                         dt,
                         r_ext,
                         r_minus,
                         nullptr);
        // Each column against its own scale: the blocks differ by orders of
        // magnitude (MPa mm against W).
        double column_error = 0.0, column_scale = 0.0;
        for (unsigned int i = 0; i < n; ++i)
          {
            column_error =
              std::max(column_error,
                       std::abs(K(i, j) - (r_plus[i] - r_minus[i]) / (2 * h)));
            column_scale = std::max(column_scale, std::abs(K(i, j)));
          }
        error = std::max(error, column_error / column_scale);
        scale = std::max(scale, column_scale);
      }
    std::cout << name << ": tangent matches finite differences to 1e-5: "
              << (error < 1e-5 ? "yes" : "NO") << std::endl;
  }
} // namespace

int
main()
{
  ThermoMechanicalSettings settings;
  settings.inertia       = true;
  settings.body_force[1] = -9.81e-3;
  const ThermoMechanicalElement element(settings);
  const Cell                    cell;
  const PartState               plate{PartState::InitialPhase::solid, 25.0};
  const PartState               stream{PartState::InitialPhase::melt, 1738.0};

  std::vector<ThermoMechanicalHistory> history(3);
  for (unsigned int q = 0; q < 3; ++q)
    {
      Tensor<2, 3> &F_n = history[q].F_history;
      F_n[0][0] = 1.02 + 0.01 * q, F_n[0][1] = 0.05, F_n[1][0] = -0.01,
      F_n[1][1] = 0.97;
      auto &C_v = history[q].viscous_deformation;
      C_v[0][0] = 1.1;
      C_v[1][1] = 0.95;
      C_v[0][1] = 0.04 * q;
      C_v[2][2] = 1.0 / (C_v[0][0] * C_v[1][1] - C_v[0][1] * C_v[0][1]);
    }
  check_tangent("solid plate cell at 900 C",
                element,
                cell,
                plate,
                history,
                {{880.0, 905.0, 930.0}},
                {{870.0, 900.0, 915.0}});
  check_tangent("stream cell in the melt range",
                element,
                cell,
                stream,
                history,
                {{1380.0, 1405.0, 1440.0}},
                {{1395.0, 1420.0, 1450.0}});

  // The u-phi-theta element (P1P1 with the temperature): the chain rule
  // through F~ = (phi J_free / J)^(1/3) F in every block, and the phi rows.
  {
    const ThermoMechanicalElement mixed(u_phi_theta(settings));
    const Cell                    mixed_cell(true);
    check_tangent("u-phi-theta: solid plate cell at 900 C",
                  mixed,
                  mixed_cell,
                  plate,
                  history,
                  {{880.0, 905.0, 930.0}},
                  {{870.0, 900.0, 915.0}});
    check_tangent("u-phi-theta: stream cell in the melt range",
                  mixed,
                  mixed_cell,
                  stream,
                  history,
                  {{1380.0, 1405.0, 1440.0}},
                  {{1395.0, 1420.0, 1450.0}});
  }

  // Re-referenced history: F_n = b_e^(1/2), C_v = I.
  {
    std::vector<ThermoMechanicalHistory> reference;
    for (const auto &h : history)
      reference.push_back(elastic_reference(h));
    const auto         geometry = cell.table.cell(0);
    const unsigned int n        = cell.fe.n_dofs_per_cell();
    const auto         compare  = [&](const char      *name,
                             const PartState &part,
                             const double     theta,
                             const double     tolerance) {
      Vector<double> d(n), d_old(n), v(n), r(n), r_reference(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int c = cell.fe.system_to_component_index(i).first;
          d[i]     = c == 2 ? theta : 4e-4 * std::sin(1.7 * i + 0.3);
          d_old[i] = c == 2 ? theta - 2.0 : 0.0;
          v[i]     = c == 2 ? 0.0 : 0.05 * std::sin(0.4 * i);
        }
      element.assemble(
        geometry, history.cbegin(), part, d, d_old, v, 1e-3, 0.0, r, nullptr);
      element.assemble(geometry,
                       reference.cbegin(),
                       part,
                       d,
                       d_old,
                       v,
                       1e-3,
                       0.0,
                       r_reference,
                       nullptr);
      r_reference -= r;
      std::cout << name << ": residual of the re-referenced history within "
                << tolerance << " of the original: "
                << (r_reference.linfty_norm() <= tolerance * r.linfty_norm()
                               ? "yes"
                               : "NO")
                << std::endl;
    };
    compare("solid plate cell at 900 C", plate, 900.0, 1e-10);
    compare("stream cell at 1600 C (melt)", stream, 1600.0, 1e-3);
  }

  // Free thermal expansion of a plate cell at 800 C: no nodal forces
  // (quasi-static, no gravity).
  {
    ThermoMechanicalSettings quiet;
    quiet.inertia = false;
    const ThermoMechanicalElement static_element(quiet);
    const auto                    geometry = cell.table.cell(0);
    const unsigned int            n        = cell.fe.n_dofs_per_cell();
    const double                  theta    = 800.0;
    const double                  stretch =
      std::exp(quiet.material.solid.thermal_expansion * (theta - 25.0) / 3.0);
    std::vector<ThermoMechanicalHistory> expanded(3);
    for (auto &h : expanded)
      h.F_history[2][2] = stretch;
    Vector<double> d(n), d_old(n), v(n), r(n);
    for (unsigned int i = 0; i < n; ++i)
      {
        const auto [c, node] = cell.fe.system_to_component_index(i);
        d[i] =
          c == 2 ? theta : (stretch - 1.0) * cell.tria.get_vertices()[node][c];
        d_old[i] = c == 2 ? theta : 0.0;
      }
    static_element.assemble(
      geometry, expanded.cbegin(), plate, d, d_old, v, 1.0, 0.0, r, nullptr);
    double force = 0.0;
    for (unsigned int i = 0; i < n; ++i)
      if (cell.fe.system_to_component_index(i).first < 2)
        force = std::max(force, std::abs(r[i]));
    // Against the nodal force of a 1e-9 strain: E * 1e-9 * area.
    std::cout << "free thermal expansion at 800 C: nodal forces below those "
                 "of a strain of 1e-9: "
              << (force < 195e3 * 1e-9 * 3e-4 ? "yes" : "NO") << std::endl;

    // The u-phi-theta element at the stress-free volume of each part, with
    // the same phi = 1 at every node: phi is the volume relative to the
    // stress-free one, so that one continuous phi carries the jump of the
    // stress-free volume between plate and solidified stream (0.935 of
    // the melt's at 600 C) without a volumetric stress.
    {
      const ThermoMechanicalElement mixed(u_phi_theta(quiet));
      const Cell                    mixed_cell(true);
      const auto                    mixed_geometry = mixed_cell.table.cell(0);
      const unsigned int            m = mixed_cell.fe.n_dofs_per_cell();
      for (const auto &[name, part, temperature] :
           {std::make_tuple("plate", plate, 800.0),
            std::make_tuple("solidified stream", stream, 600.0)})
        {
          const double J_free =
            mixed.law().stress_free_volume(temperature, part).ratio;
          std::vector<ThermoMechanicalHistory> at_rest(3);
          for (auto &h : at_rest)
            for (unsigned int i = 0; i < 3; ++i)
              h.F_history[i][i] = std::cbrt(J_free);
          Vector<double> dm(m), dm_old(m), vm(m), rm(m);
          for (unsigned int i = 0; i < m; ++i)
            {
              const unsigned int c =
                mixed_cell.fe.system_to_component_index(i).first;
              dm[i]     = c == 2 ? temperature : c == 3 ? 1.0 : 0.0;
              dm_old[i] = dm[i];
            }
          mixed.assemble(mixed_geometry,
                         at_rest.cbegin(),
                         part,
                         dm,
                         dm_old,
                         vm,
                         1.0,
                         0.0,
                         rm,
                         nullptr);
          double mixed_force = 0.0, volume_residual = 0.0;
          for (unsigned int i = 0; i < m; ++i)
            {
              const unsigned int c =
                mixed_cell.fe.system_to_component_index(i).first;
              if (c < 2)
                mixed_force = std::max(mixed_force, std::abs(rm[i]));
              else if (c == 3)
                volume_residual = std::max(volume_residual, std::abs(rm[i]));
            }
          std::cout << "u-phi-theta, " << name << " at " << temperature
                    << " C at its stress-free volume J_free = "
                    << std::setprecision(4) << J_free << std::setprecision(6)
                    << " with phi = 1: nodal forces and phi residual below "
                       "those of a strain of 1e-9: "
                    << (mixed_force < 195e3 * 1e-9 * 3e-4 &&
                            volume_residual < 1389.0 * 1e-9 * 3e-4
                          ? "yes"
                          : "NO")
                    << std::endl;
        }
    }

    // Adiabatic heating: uniform theta_n = 500 C, r_ext = 50 W/mm^3.
    const double r_ext = 50.0, dt = 0.01, theta_n = 500.0;
    const auto   c0 = static_element.law()
                      .caloric_response(theta_n, theta_n, dt, plate)
                      .heat_capacity;
    // c_0 is constant in the solid far from the melt range.
    const std::vector<ThermoMechanicalHistory> fresh(3);
    for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int c = cell.fe.system_to_component_index(i).first;
        d[i]                 = c == 2 ? theta_n + r_ext * dt / c0 : 0.0;
        d_old[i]             = c == 2 ? theta_n : 0.0;
      }
    static_element.assemble(
      geometry, fresh.cbegin(), plate, d, d_old, v, dt, r_ext, r, nullptr);
    double heat = 0.0;
    for (unsigned int i = 0; i < n; ++i)
      if (cell.fe.system_to_component_index(i).first == 2)
        heat = std::max(heat, std::abs(r[i]));
    std::cout << "adiabatic heating by r_ext: thermal residual below 1e-9 of "
                 "r_ext times the cell volume: "
              << (heat < 1e-9 * r_ext * 3.6e-4 ? "yes" : "NO") << std::endl;
  }
}
