set(TEST_TARGET ded_deposition)
deal_ii_pickup_tests()
