# SPDX-License-Identifier: MIT
fdisim_add_test(test_mrac
  SOURCES
    test_mrac_adaptation.cpp
    test_mrac_design.cpp
    test_mrac_filters.cpp
  LIBS fdisim_mrac)

# The linear-model experiments of Rupp Fig. 7 (and the reduced-design cases): a few 60 s runs.
fdisim_add_test(test_mrac_linear
  SOURCES test_mrac_linear_experiments.cpp
  LIBS fdisim_mrac
  LABELS e2e)

# The MRAC inside the full simulation: the mrac-*.yaml scenarios through the harness.
fdisim_add_test(test_mrac_scenarios
  SOURCES test_mrac_scenarios.cpp
  LIBS fdisim_harness
  LABELS e2e)
