# SPDX-License-Identifier: MIT
# numerics/ on its own: links nothing of the project but fdisim_numerics (Eigen only).
fdisim_add_test(test_numerics
  SOURCES
    dare_test.cpp
    discretize_test.cpp
    filters_test.cpp
    kalman_filter_test.cpp
    linear_model_test.cpp
    statistics_test.cpp
  LIBS fdisim_numerics)
