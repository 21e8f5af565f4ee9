// The tangents of the heat-balance cell (heat capacity, conduction and
// transformation heat source of the phase-mixture law, all depending on
// theta) and of the convection-radiation boundary face against central
// finite differences of their residuals, on a triangle whose nodes lie in
// the solid, in the melt range and in the melt. The straight-edge form of
// the surface term (for the alpha-shape boundary of a PFEM step) equals
// the face term on the same edge. Bad surface coefficients
// give an InputError naming the parameter.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>

#include <surfin/base/input_error.h>
#include <surfin/thermal/heat_balance.h>

#include <array>
#include <cmath>
#include <iostream>

using namespace dealii;

int
main()
{
  Triangulation<2>      triangulation;
  std::vector<Point<2>> vertices = {{0.0, 0.0}, {0.03, 0.005}, {0.01, 0.025}};
  std::vector<CellData<2>> cells(1, CellData<2>(3));
  cells[0].vertices = {0, 1, 2};
  triangulation.create_triangulation(vertices, cells, SubCellData());
  const FE_SimplexP<2> fe(1);
  const MappingFE<2>   mapping(fe);
  DoFHandler<2>        dof_handler(triangulation);
  dof_handler.distribute_dofs(fe);
  const auto cell = dof_handler.begin_active();

  const surfin::materials::PhaseMixture law(
    surfin::materials::PhaseMixtureParameters{});
  const surfin::materials::PartState stream{
    surfin::materials::PartState::InitialPhase::melt, 1738.0};
  const surfin::thermal::HeatBalanceMaterial material =
    [&](const unsigned int,
        const double theta,
        const double old_theta,
        const double dt) {
      return law.caloric_response(theta, old_theta, dt, stream);
    };
  surfin::thermal::SurfaceHeatLoss loss;
  loss.heat_transfer_coefficient = 800e-6;
  loss.emissivity                = 0.81;

  const std::vector<double> theta     = {1320.0, 1405.0, 1480.0};
  const std::vector<double> old_theta = {1340.0, 1430.0, 1490.0};
  const double              dt        = 1e-3;

  FEValues<2>     fe_values(mapping,
                        fe,
                        QGaussSimplex<2>(2),
                        update_values | update_gradients | update_JxW_values);
  FEFaceValues<2> face_values(mapping,
                              fe,
                              QGauss<1>(2),
                              update_values | update_JxW_values);
  fe_values.reinit(cell);
  face_values.reinit(cell, 0);

  const auto check = [&](const char *name, const auto &residual_of) {
    Vector<double>     r(3), r_plus(3), r_minus(3);
    FullMatrix<double> K(3, 3), unused(3, 3);
    residual_of(theta, r, &K);
    double       error = 0.0, scale = 0.0;
    const double h = 1e-4;
    for (unsigned int j = 0; j < 3; ++j)
      {
        std::vector<double> plus = theta, minus = theta;
        plus[j] += h;
        minus[j] -= h;
        residual_of(plus, r_plus, nullptr);
        residual_of(minus, r_minus, nullptr);
        for (unsigned int i = 0; i < 3; ++i)
          {
            error = std::max(error,
                             std::abs(K(i, j) -
                                      (r_plus[i] - r_minus[i]) / (2.0 * h)));
            scale = std::max(scale, std::abs(K(i, j)));
          }
      }
    std::cout << name << ": tangent matches finite differences to 1e-6: "
              << (error < 1e-6 * scale ? "yes" : "NO") << std::endl;
  };
  check("heat balance cell",
        [&](const std::vector<double> &t,
            Vector<double>            &r,
            FullMatrix<double>        *K) {
          surfin::thermal::heat_balance_cell(
            fe_values, t, old_theta, dt, material, r, K);
        });
  check("convection and radiation face",
        [&](const std::vector<double> &t,
            Vector<double>            &r,
            FullMatrix<double>        *K) {
          surfin::thermal::surface_heat_loss_face(face_values, t, loss, r, K);
        });

  {
    // Face 0 of the triangle joins vertices 0 and 1.
    Vector<double>     r_face(3), r_edge(2);
    FullMatrix<double> K_edge(2, 2);
    surfin::thermal::surface_heat_loss_face(
      face_values, theta, loss, r_face, nullptr);
    surfin::thermal::surface_heat_loss_edge(
      vertices[0], vertices[1], theta[0], theta[1], loss, r_edge, &K_edge);
    const double difference = std::max(std::abs(r_face[0] - r_edge[0]),
                                       std::abs(r_face[1] - r_edge[1]));
    std::cout << "edge term equals the face term: "
              << (difference <= 1e-14 * r_edge.linfty_norm() ? "yes" : "NO")
              << std::endl;
    const double   h = 1e-4;
    Vector<double> r_plus(2), r_minus(2);
    double         error = 0.0;
    for (unsigned int j = 0; j < 2; ++j)
      {
        std::array<double, 2> plus = {{theta[0], theta[1]}}, minus = plus;
        plus[j] += h;
        minus[j] -= h;
        surfin::thermal::surface_heat_loss_edge(
          vertices[0], vertices[1], plus[0], plus[1], loss, r_plus, nullptr);
        surfin::thermal::surface_heat_loss_edge(
          vertices[0], vertices[1], minus[0], minus[1], loss, r_minus, nullptr);
        for (unsigned int i = 0; i < 2; ++i)
          error = std::max(error,
                           std::abs(K_edge(i, j) -
                                    (r_plus[i] - r_minus[i]) / (2 * h)) /
                             std::abs(K_edge(i, i)));
      }
    std::cout << "edge tangent matches finite differences to 1e-6: "
              << (error < 1e-6 ? "yes" : "NO") << std::endl;
  }
  for (const auto &[name, value] :
       {std::pair<std::string, std::string>{"emissivity", "1.5"},
        {"heat transfer coefficient", "-1e-6"}})
    {
      ParameterHandler prm;
      surfin::thermal::SurfaceHeatLoss::declare_parameters(prm);
      prm.set(name, value);
      try
        {
          loss.parse_parameters(prm, -273.15);
          std::cout << name << " = " << value << ": accepted (wrong)"
                    << std::endl;
        }
      catch (const surfin::InputError &error)
        {
          std::cout << error.what() << std::endl;
        }
    }
}
