surfin_pickup_tests(
  <surfin/remeshing/alpha_shape_mesher.h>
  <surfin/remeshing/point_adaptivity.h>
  <deal.II/base/parameter_handler.h>)
