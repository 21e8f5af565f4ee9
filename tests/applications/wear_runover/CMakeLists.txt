set(TEST_TARGET wear_runover)
deal_ii_pickup_tests()
