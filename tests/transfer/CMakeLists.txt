surfin_pickup_tests(
  <surfin/transfer/state_transfer.h>)
