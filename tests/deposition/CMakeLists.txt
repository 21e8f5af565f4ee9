surfin_pickup_tests(
  <surfin/deposition/deposition_pfem.h>
  <surfin/base/application.h>)
