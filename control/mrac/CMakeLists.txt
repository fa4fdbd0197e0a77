# SPDX-License-Identifier: MIT
# MRAC reconfiguration (Rupp ch. 2): design (matching solve, model reduction) and the
# adaptive controller. Eigen and model/ (the design from the aircraft model).
add_library(fdisim_mrac STATIC
  balanced_truncation.cpp
  matching.cpp
  mrac.cpp
  pitch_design.cpp
  polynomial.cpp
  rupp_pitch_model.cpp
  state_space.cpp
  zoh_filter.cpp)
target_link_libraries(fdisim_mrac PUBLIC fdisim_model PRIVATE fdisim_options)
