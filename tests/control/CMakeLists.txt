# SPDX-License-Identifier: MIT
fdisim_add_test(test_control
  SOURCES
    test_autopilot.cpp
    test_autopilot_closed_loop.cpp
  LIBS fdisim_control fdisim_plant fdisim_config)

# Research probe (-DFDISIM_BUILD_PROBES=ON): prints the autopilot's reaction to a SMAC-FDI
# excitation (the AHE delay lambda) and the cost of one Autopilot::step.
if(FDISIM_BUILD_PROBES)
add_executable(autopilot_excitation_lag autopilot_excitation_lag.cpp)
target_link_libraries(autopilot_excitation_lag PRIVATE fdisim_control fdisim_plant fdisim_config fdisim_options)
target_compile_definitions(autopilot_excitation_lag PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
add_subdirectory(mrac)
