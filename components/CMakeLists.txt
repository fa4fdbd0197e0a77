# SPDX-License-Identifier: MIT
# What the recorder writes and what the scoring reads: CSV files, their replay, FDI scores,
# flight metrics, the scoring of a run.
add_library(fdisim_record STATIC
  record/csv_writer.cpp
  record/fdi_scoring.cpp
  record/flight_metrics.cpp
  record/pitch_tracking.cpp
  record/record_replay.cpp
  record/run_scoring.cpp)
target_link_libraries(fdisim_record PUBLIC fdisim_control PRIVATE fdisim_options)

# The component adapters: each binds one algorithm block to its topics (ports, conversions
# to and from the generated types). The assembly builds a scenario's components.
add_library(fdisim_components STATIC
  assembly.cpp
  autopilot_component.cpp
  mrac_component.cpp
  block_params.cpp
  diagnoser_component.cpp
  msg_convert.cpp
  plant_component.cpp
  recorder_component.cpp
  sample_checks.cpp
  sensors_component.cpp)
target_link_libraries(fdisim_components
  PUBLIC fdisim_runtime fdisim_config fdisim_record fdisim_plant fdisim_control fdisim_mrac
         fdisim_msgs
  PRIVATE fdisim_options)
