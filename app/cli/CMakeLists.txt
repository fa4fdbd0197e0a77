# SPDX-License-Identifier: MIT
# The executables, all in build/bin/: `fdisim` (every command) and one thin executable per
# deployable component over dds::run_component_process.
add_executable(fdisim
  fdisim_main.cpp
  bench_modes.cpp
  campaign_command.cpp
  ctl_command.cpp
  describe_command.cpp
  mrac_design_command.cpp
  mrac_plot_command.cpp
  plot_command.cpp
  progress.cpp
  stop_signals.cpp
  sfdi_tune_command.cpp
  view_command.cpp)
target_link_libraries(fdisim PRIVATE
  fdisim_run fdisim_harness fdisim_plot fdisim_mrac fdisim_campaign fdisim_dds fdisim_view
  fdisim_version
  fdisim_options CLI11::CLI11)
target_compile_definitions(fdisim PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Plugins (config/plugins.h) resolve fdisim's own symbols against the executable.
set_target_properties(fdisim PROPERTIES ENABLE_EXPORTS ON)

foreach(component plant sensors autopilot recorder)
  add_executable(fdisim-${component} component_main.cpp)
  target_compile_definitions(fdisim-${component} PRIVATE FDISIM_COMPONENT="${component}")
  target_link_libraries(fdisim-${component} PRIVATE fdisim_dds fdisim_options)
endforeach()
add_executable(fdisim-coordinator coordinator_main.cpp)
target_link_libraries(fdisim-coordinator PRIVATE fdisim_dds fdisim_options)

set_target_properties(fdisim fdisim-plant fdisim-sensors fdisim-autopilot fdisim-recorder
  fdisim-coordinator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
