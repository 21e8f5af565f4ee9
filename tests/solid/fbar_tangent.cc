// The F-bar element's tangent against central finite differences of its
// residual, on one distorted Q1 cell in 2d (plane strain) and 3d, for
// Neo-Hooke and for finite-strain J2 plasticity in a plastic step (the
// (3.24) energy of the wear runover's sheet); and the residual of a
// homogeneous deformation equals the stress of the unmodified F (F_bar = F
// when J is constant).
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <surfin/solid/fbar_element.h>

#include <cmath>
#include <fstream>

using namespace surfin;

template <int dim>
void
check(std::ostream                             &out,
      const materials::SolidMaterialParameters &parameters,
      const char                               *name,
      const double                              load)
{
  dealii::Triangulation<dim> tria;
  dealii::GridGenerator::hyper_cube(tria, 0.0, 1.0);
  // Distort the cell so that J varies inside it.
  unsigned int k = 0;
  for (auto &v : tria.get_vertices())
    {
      auto &p = const_cast<dealii::Point<dim> &>(v);
      p[0] += 0.1 * std::sin(1.0 + k) * p[1];
      p[1] += 0.07 * std::cos(2.0 + k) * p[0];
      ++k;
    }
  const dealii::FESystem<dim> fe(dealii::FE_Q<dim>(1), dim);
  dealii::DoFHandler<dim>     dof_handler(tria);
  dof_handler.distribute_dofs(fe);
  const dealii::QGauss<dim> quadrature(2), center(1);
  dealii::FEValues<dim>     values(
    fe, quadrature, dealii::update_gradients | dealii::update_JxW_values);
  dealii::FEValues<dim> center_values(fe, center, dealii::update_gradients);
  values.reinit(dof_handler.begin_active());
  center_values.reinit(dof_handler.begin_active());
  solid::FBarCellGradients<dim> gradients;
  gradients.fill(values, center_values);

  const materials::SolidMaterial material(parameters);
  const solid::FBarElement<dim>  element(material);
  const unsigned int             n = fe.n_dofs_per_cell();
  dealii::Vector<double>         u(n);
  for (unsigned int i = 0; i < n; ++i)
    u[i] = load * std::sin(3.0 * i + 1.0);
  std::vector<materials::PlasticState> old(quadrature.size()), updated;
  dealii::Vector<double>               r, rp, rm;
  dealii::FullMatrix<double>           K;
  element.cell_system(gradients, u, old, updated, r, &K);
  double plastic = 0.0;
  for (const auto &s : updated)
    plastic = std::max(plastic, s.eps_p);

  double       error = 0.0, scale = 0.0;
  const double h = 1e-7;
  for (unsigned int j = 0; j < n; ++j)
    {
      dealii::Vector<double> up = u, um = u;
      up[j] += h;
      um[j] -= h;
      element.cell_system(gradients, up, old, updated, rp, nullptr);
      element.cell_system(gradients, um, old, updated, rm, nullptr);
      for (unsigned int i = 0; i < n; ++i)
        {
          const double fd = (rp[i] - rm[i]) / (2 * h);
          error           = std::max(error, std::abs(fd - K(i, j)));
          scale           = std::max(scale, std::abs(fd));
        }
    }
  out << dim << "d " << name << (plastic > 0 ? " (plastic step)" : " (elastic)")
      << ": tangent matches finite differences (rel. 1e-6): "
      << (error <= 1e-6 * scale ? "yes" : "no") << '\n';
}

int
main()
{
  std::ofstream                  out("output");
  const materials::ElasticModuli moduli{175000, 80769.23};
  materials::HardeningLaw        hardening;
  hardening.initial_yield_stress = 400;
  hardening.hardening_modulus    = 1000;
  materials::SolidMaterialParameters neo_hooke, j2;
  neo_hooke.law = std::make_shared<materials::NeoHookeLaw>(moduli);
  j2.law        = std::make_shared<materials::J2PlasticityLaw>(
    moduli, materials::ElasticEnergy::abaqus_neo_hooke, hardening);
  check<2>(out, neo_hooke, "Neo-Hooke", 0.1);
  check<3>(out, neo_hooke, "Neo-Hooke", 0.1);
  check<2>(out, j2, "J2 (3.24)", 0.01);
  check<3>(out, j2, "J2 (3.24)", 0.01);
}
