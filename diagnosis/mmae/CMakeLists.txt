# SPDX-License-Identifier: MIT
# MMAE and EMMAE (Rupp ch. 3-4): Kalman / EKF banks with Bayesian hypothesis testing. The
# Kalman filter, Euler discretisation and the densities are numerics/'s.
add_library(fdisim_mmae STATIC
  declaration.cpp
  emmae.cpp
  failure_ekf.cpp
  hypothesis.cpp
  hypothesis_probabilities.cpp
  measurement_noise.cpp
  mmae.cpp
  mmae_diagnoser.cpp
  model_variants.cpp
  rupp_model.cpp
  scaled_model.cpp
  turbulence_noise.cpp)
target_link_libraries(fdisim_mmae PUBLIC fdisim_diagnosis_api fdisim_fields PRIVATE fdisim_options)

