# SPDX-License-Identifier: MIT
# MMAE and EMMAE (Rupp ch. 3-4): Kalman / EKF banks with Bayesian hypothesis testing.
add_library(fdisim_mmae STATIC
  chi_square.cpp
  declaration.cpp
  emmae.cpp
  failure_ekf.cpp
  gaussian.cpp
  hypothesis.cpp
  hypothesis_probabilities.cpp
  kalman_filter.cpp
  linear_model.cpp
  mmae.cpp
  mmae_diagnoser.cpp
  rupp_model.cpp
  scaled_model.cpp)
target_link_libraries(fdisim_mmae PUBLIC fdisim_diagnosis_api fdisim_fields PRIVATE fdisim_options)

