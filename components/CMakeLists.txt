# SPDX-License-Identifier: MIT
# Configuration readers (YAML -> structs): the only place yaml-cpp is used.
add_library(fdisim_config STATIC
  config/config_error.cpp
  config/yaml_reader.cpp
  config/field_visitors.cpp
  config/describe.cpp
  config/aircraft_file.cpp
  config/scenario_file.cpp
  config/autopilot_gains_file.cpp
  config/diagnosers_file.cpp
  config/diagnoser_changes_file.cpp
  runtime/membership.cpp
  config/diagnoser_kinds.cpp
  config/diagnoser_builtin_kinds.cpp
  config/plugins.cpp
  config/diagnosers/sfdi_kind.cpp
  config/diagnosers/smac_fdi_kind.cpp
  config/diagnosers/mmae_setup.cpp
  config/diagnosers/mmae_thesis_bank.cpp
  config/diagnosers/mmae_kind.cpp
  config/diagnosers/emmae_kind.cpp
  config/diagnosers/external_kind.cpp)
target_link_libraries(fdisim_config
  PUBLIC fdisim_fields fdisim_plant fdisim_control fdisim_diagnosis_api fdisim_sfdi fdisim_smac_fdi fdisim_mmae
         yaml-cpp ${CMAKE_DL_LIBS}
  PRIVATE fdisim_options)

# Build facts for the manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE FDISIM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FDISIM_GIT_COMMIT)
  set(FDISIM_GIT_COMMIT unknown)
endif()
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/components/version.h @ONLY)

# The component runtime (ports, in-process bus), the component adapters and the run.
add_library(fdisim_runtime STATIC
  runtime/component.cpp
  runtime/digest.cpp
  runtime/in_process_runner.cpp
  runtime/run_fingerprint.cpp
  record/csv_writer.cpp
  record/fdi_scoring.cpp
  record/flight_metrics.cpp
  run/run_directory.cpp
  run/run_files.cpp
  assembly.cpp
  autopilot_component.cpp
  mrac_component.cpp
  block_params.cpp
  diagnoser_component.cpp
  external_diagnoser_component.cpp
  msg_convert.cpp
  plant_component.cpp
  recorder_component.cpp
  sensors_component.cpp
  simulation.cpp)
target_link_libraries(fdisim_runtime
  PUBLIC fdisim_config fdisim_plant fdisim_control fdisim_mrac fdisim_msgs
  PRIVATE fdisim_options nlohmann_json::nlohmann_json)
target_include_directories(fdisim_runtime PUBLIC ${PROJECT_BINARY_DIR}/generated)

# The test harness for users' integration tests (docs/EXTENDING.md).
add_library(fdisim_harness STATIC harness/harness.cpp)
target_link_libraries(fdisim_harness PUBLIC fdisim_runtime PRIVATE fdisim_options)

# Monte Carlo campaigns: campaign file, draws, in-process runner pool, SQLite results, report
# (docs/CAMPAIGNS.md). No DDS.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
add_library(fdisim_campaign STATIC
  campaign/campaign_file.cpp
  campaign/campaign_draw.cpp
  campaign/campaign_db.cpp
  campaign/campaign_runner.cpp
  campaign/campaign_report.cpp)
target_link_libraries(fdisim_campaign
  PUBLIC fdisim_runtime SQLite::SQLite3 Threads::Threads PRIVATE fdisim_options)

# Figures of a run directory (gnuplot draws them from the CSVs).
add_library(fdisim_plot STATIC
  plot/gnuplot_figure.cpp
  plot/run_plots.cpp)
target_link_libraries(fdisim_plot PUBLIC fdisim_config PRIVATE fdisim_options)

add_executable(fdisim
  cli/fdisim_main.cpp
  cli/describe_command.cpp
  cli/mrac_design_command.cpp
  cli/mrac_plot_command.cpp
  cli/plot_command.cpp
  cli/campaign_command.cpp
  cli/progress.cpp
  cli/sfdi_tune_command.cpp)
target_link_libraries(fdisim PRIVATE fdisim_runtime fdisim_harness fdisim_plot fdisim_mrac fdisim_options CLI11::CLI11)
target_link_libraries(fdisim PRIVATE fdisim_campaign)
target_compile_definitions(fdisim PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Plugins (components/config/plugins.h) resolve fdisim's own symbols against the executable.
set_target_properties(fdisim PROPERTIES ENABLE_EXPORTS ON)

# The multi-process runtime over Fast DDS: DDS ports, member processes, coordinator, launch.
# (The only targets that include the DCPS headers; kept apart so the rest compiles fast.)
add_library(fdisim_dds STATIC
  dds/component_process.cpp
  dds/control.cpp
  dds/dds_ports.cpp
  dds/participant.cpp
  dds/wiring.cpp
  coordinator/coordinator.cpp
  coordinator/ledger.cpp
  launch/domain_claim.cpp
  launch/launch.cpp
  launch/shm_cleanup.cpp)
target_link_libraries(fdisim_dds
  PUBLIC fdisim_runtime fdisim_msgs_pubsub fdisim_run_control_pubsub fastrtps
  PRIVATE fdisim_options nlohmann_json::nlohmann_json CLI11::CLI11)

target_sources(fdisim PRIVATE cli/bench_modes.cpp cli/ctl_command.cpp)
target_link_libraries(fdisim PRIVATE fdisim_dds)

# One executable per deployable component (thin mains over run_component_process).
foreach(component plant sensors autopilot recorder)
  add_executable(fdisim-${component} cli/component_main.cpp)
  target_compile_definitions(fdisim-${component} PRIVATE FDISIM_COMPONENT="${component}")
  target_link_libraries(fdisim-${component} PRIVATE fdisim_dds fdisim_options)
endforeach()
add_executable(fdisim-coordinator cli/coordinator_main.cpp)
target_link_libraries(fdisim-coordinator PRIVATE fdisim_dds fdisim_options)
