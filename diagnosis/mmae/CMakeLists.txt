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
target_link_libraries(fdisim_mmae PUBLIC Eigen3::Eigen fdisim_diagnosis_api fdisim_fields PRIVATE fdisim_options)
target_include_directories(fdisim_mmae PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fdisim_mmae PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MAX_ALIGN_BYTES=0)

# Cost per step of each bank (a benchmark command, not a test).
add_executable(bench_mmae bench_mmae.cpp)
target_link_libraries(bench_mmae PRIVATE fdisim_mmae fdisim_options)
