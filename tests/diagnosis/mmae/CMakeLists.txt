# SPDX-License-Identifier: MIT
fdisim_add_test(test_mmae_thesis
  SOURCES thesis_experiments_test.cpp
  LIBS fdisim_mmae fdisim_plant
  LABELS e2e)
