# SPDX-License-Identifier: MIT
fdisim_add_test(test_mrac
  SOURCES
    test_mrac_adaptation.cpp
    test_mrac_design.cpp
    test_mrac_filters.cpp
  LIBS fdisim_mrac)
