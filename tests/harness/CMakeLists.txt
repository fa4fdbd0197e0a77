# SPDX-License-Identifier: MIT
# The harness users call from their own integration tests, used here from Catch2.
fdisim_add_test(test_harness
  SOURCES test_harness.cpp test_diagnoser_aircraft.cpp test_output_integrity.cpp
  LIBS fdisim_harness
  LABELS e2e)
