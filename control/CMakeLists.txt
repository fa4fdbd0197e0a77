# SPDX-License-Identifier: MIT
# Autopilot and (later) MRAC. Depends on model/ only.
add_library(fdisim_control STATIC
  autopilot.cpp
  autopilot_setup.cpp)
target_link_libraries(fdisim_control PUBLIC fdisim_model PRIVATE fdisim_options)
add_subdirectory(mrac)
