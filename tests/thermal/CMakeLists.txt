surfin_pickup_tests(
  <surfin/thermal/heat_balance.h>
  <surfin/materials/phase_mixture.h>
  <deal.II/dofs/dof_handler.h>
  <deal.II/fe/fe_simplex_p.h>
  <deal.II/fe/fe_values.h>
  <deal.II/grid/tria.h>)
