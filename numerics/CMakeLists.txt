# SPDX-License-Identifier: MIT
# Numerics shared by every layer: seeded random streams with our own normal transform, angle
# units, linear and discrete models, discretisation (Eigen's MatrixFunctions), the DARE, the
# Kalman filter, filters and statistics. Eigen only.
add_library(fdisim_numerics STATIC
  chi_square.cpp
  dare.cpp
  discretize.cpp
  gaussian.cpp
  kalman_filter.cpp
  linear_model.cpp
  random.cpp)
target_link_libraries(fdisim_numerics PUBLIC Eigen3::Eigen PRIVATE fdisim_options)
target_include_directories(fdisim_numerics PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fdisim_numerics PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MAX_ALIGN_BYTES=0)
