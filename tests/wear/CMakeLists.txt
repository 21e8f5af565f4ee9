surfin_pickup_tests(
  <surfin/wear/wear_runover.h>
  <surfin/base/application.h>
  <deal.II/base/parameter_handler.h>)
