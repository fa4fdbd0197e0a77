# SPDX-License-Identifier: MIT
# MRAC reconfiguration (Rupp ch. 2): design (matching solve, model reduction) and the
# adaptive controller. Eigen only.
add_library(fdisim_mrac STATIC
  balanced_truncation.cpp
  matching.cpp
  mrac.cpp
  polynomial.cpp
  rupp_pitch_model.cpp
  state_space.cpp
  zoh_filter.cpp)
target_link_libraries(fdisim_mrac PUBLIC Eigen3::Eigen PRIVATE fdisim_options)
