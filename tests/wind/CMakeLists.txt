# SPDX-License-Identifier: MIT
fdisim_add_test(test_wind
  SOURCES
    dryden_filter_test.cpp
    dryden_statistics_test.cpp
    wind_model_test.cpp
  LIBS fdisim_plant)
