// The wear runover's sheet element, the Q1 F-bar element in plane strain, on
// the elastoplastic Cook's membrane of Simo & Armero (1992), Int. J. Numer.
// Meth. Engng. 33, 1413-1449, section 6: E = 206.9, nu = 0.29, saturation
// hardening, a vertical dead load of total 5 on the right edge. Published
// tip displacements on fine meshes are about 6.93-7.00 (code_aster
// validation test ssnp179a: 7.00031; FinEALE with 16-32 elements per side:
// 6.92-6.93). The F-bar element must come within 3 % of that interval with
// 16 x 16 quadrilaterals.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/numerics/vector_tools.h>

#include <surfin/solid/fbar_element.h>

#include <fstream>
#include <iomanip>

using namespace surfin;

int
main()
{
  constexpr int                   dim               = 2;
  const unsigned int              elements_per_side = 16;
  const double                    total_load = 5.0, edge_length = 16.0;
  const unsigned int              load_steps = 10;
  dealii::Triangulation<dim>      tria;
  const std::vector<unsigned int> repetitions(dim, elements_per_side);
  // Unit square, colorized: id 0 is the left (clamped), id 1 the right
  // (loaded) edge; then mapped onto the corners (0,0), (48,44), (48,60),
  // (0,44).
  dealii::GridGenerator::subdivided_hyper_rectangle(
    tria, repetitions, dealii::Point<dim>(), dealii::Point<dim>(1, 1), true);
  dealii::GridTools::transform(
    [](const dealii::Point<dim> &p) {
      return dealii::Point<dim>(48.0 * p[0],
                                44.0 * p[0] + p[1] * (44.0 - 28.0 * p[0]));
    },
    tria);

  const dealii::FESystem<dim> fe(dealii::FE_Q<dim>(1), dim);
  dealii::DoFHandler<dim>     dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  dealii::AffineConstraints<double> constraints;
  dealii::VectorTools::interpolate_boundary_values(
    dof_handler, 0, dealii::Functions::ZeroFunction<dim>(dim), constraints);
  constraints.close();
  dealii::DynamicSparsityPattern dsp(dof_handler.n_dofs());
  dealii::DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
  dealii::SparsityPattern sparsity;
  sparsity.copy_from(dsp);
  dealii::SparseMatrix<double> matrix(sparsity);

  materials::HardeningLaw hardening;
  hardening.type = materials::HardeningLaw::Type::saturation_linear;
  hardening.initial_yield_stress = 0.45;
  hardening.saturation_stress    = 0.715;
  hardening.saturation_rate      = 16.93;
  hardening.hardening_modulus    = 0.12924;
  materials::SolidMaterialParameters parameters;
  parameters.law = std::make_shared<materials::J2PlasticityLaw>(
    materials::ElasticModuli{164.206349206349, 80.1937984496124},
    materials::ElasticEnergy::neo_hooke,
    hardening);
  const materials::SolidMaterial material(parameters);
  const solid::FBarElement<dim>  element(material);

  const dealii::QGauss<dim>     quadrature(2), center(1);
  const dealii::QGauss<dim - 1> face_quadrature(2);
  dealii::FEValues<dim>         values(
    fe, quadrature, dealii::update_gradients | dealii::update_JxW_values);
  dealii::FEValues<dim>     center_values(fe, center, dealii::update_gradients);
  dealii::FEFaceValues<dim> face_values(
    fe, face_quadrature, dealii::update_values | dealii::update_JxW_values);
  const unsigned int                   n   = fe.n_dofs_per_cell();
  const unsigned int                   n_q = quadrature.size();
  std::vector<materials::PlasticState> accepted(tria.n_active_cells() * n_q),
    updated(accepted.size());
  dealii::Vector<double> solution(dof_handler.n_dofs()),
    update(dof_handler.n_dofs()), rhs(dof_handler.n_dofs());
  std::vector<dealii::types::global_dof_index> dofs(n);

  // rhs = f_ext - f_int (constrained rows zero), and the tangent.
  const auto assemble = [&](const double load) {
    matrix = 0;
    rhs    = 0;
    solid::FBarCellGradients<dim>        gradients;
    dealii::Vector<double>               u_cell(n), r_cell;
    dealii::FullMatrix<double>           K_cell;
    std::vector<materials::PlasticState> old(n_q), cell_updated;
    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        values.reinit(cell);
        center_values.reinit(cell);
        gradients.fill(values, center_values);
        cell->get_dof_indices(dofs);
        for (unsigned int i = 0; i < n; ++i)
          u_cell[i] = solution[dofs[i]];
        const unsigned int first = cell->active_cell_index() * n_q;
        std::copy(accepted.begin() + first,
                  accepted.begin() + first + n_q,
                  old.begin());
        element.cell_system(
          gradients, u_cell, old, cell_updated, r_cell, &K_cell);
        std::copy(cell_updated.begin(),
                  cell_updated.end(),
                  updated.begin() + first);
        r_cell *= -1.0;
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == 1)
            {
              face_values.reinit(cell, f);
              for (unsigned int q = 0; q < face_quadrature.size(); ++q)
                for (unsigned int i = 0; i < n; ++i)
                  if (fe.system_to_component_index(i).first == 1)
                    r_cell[i] += load / edge_length *
                                 face_values.shape_value(i, q) *
                                 face_values.JxW(q);
            }
        constraints.distribute_local_to_global(
          K_cell, r_cell, dofs, matrix, rhs);
      }
  };

  bool converged = true;
  for (unsigned int step = 1; step <= load_steps && converged; ++step)
    {
      const double load = total_load * step / load_steps;
      converged         = false;
      for (unsigned int it = 0; it < 30; ++it)
        {
          assemble(load);
          if (rhs.l2_norm() <= 1e-10 * total_load)
            {
              converged = true;
              break;
            }
          dealii::SparseDirectUMFPACK direct;
          direct.initialize(matrix);
          direct.vmult(update, rhs);
          constraints.distribute(update);
          solution += update;
        }
      accepted = updated;
    }

  double tip = 0.0;
  for (const auto &cell : dof_handler.active_cell_iterators())
    for (const unsigned int v : cell->vertex_indices())
      if (cell->vertex(v).distance(dealii::Point<dim>(48, 60)) < 1e-9)
        tip = solution[cell->vertex_dof_index(v, 1)];

  std::ofstream out("output");
  out << "Newton converged in every load step: " << (converged ? "yes" : "no")
      << '\n'
      << "F-bar Q1, " << elements_per_side << " x " << elements_per_side
      << ": tip u_y within 3 % of 6.93-7.00: "
      << (tip >= 0.97 * 6.93 && tip <= 1.03 * 7.00 ? "yes" : "no") << '\n';
  std::cout << "tip u_y = " << std::setprecision(6) << tip << std::endl;
}
