# SPDX-License-Identifier: MIT
# Autopilot and (later) MRAC. Depends on Eigen and plant/ value types only.
add_library(fdisim_control STATIC
  autopilot.cpp
  autopilot_setup.cpp)
target_link_libraries(fdisim_control PUBLIC fdisim_plant PRIVATE fdisim_options)
add_subdirectory(mrac)
