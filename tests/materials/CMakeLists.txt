surfin_pickup_tests(
  <surfin/materials/j2_plasticity.h>
  <surfin/materials/phase_mixture.h>)
