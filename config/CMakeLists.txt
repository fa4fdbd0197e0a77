# SPDX-License-Identifier: MIT
# Configuration readers (YAML -> structs) and the diagnoser kinds: the only place yaml-cpp is
# used.
add_library(fdisim_config STATIC
  config_error.cpp
  yaml_reader.cpp
  scenario_diff.cpp
  field_visitors.cpp
  describe.cpp
  aircraft_entry.cpp
  aircraft_file.cpp
  scenario_file.cpp
  rate_checks.cpp
  faults_file.cpp
  scenario_base.cpp
  autopilot_gains_file.cpp
  diagnosers_file.cpp
  diagnoser_changes_file.cpp
  diagnoser_kinds.cpp
  diagnoser_builtin_kinds.cpp
  plugins.cpp
  diagnosers/sfdi_kind.cpp
  diagnosers/smac_fdi_kind.cpp
  diagnosers/mmae_setup.cpp
  diagnosers/mmae_thesis_bank.cpp
  diagnosers/mmae_kind.cpp
  diagnosers/emmae_kind.cpp
  diagnosers/external_kind.cpp)
target_link_libraries(fdisim_config
  PUBLIC fdisim_fields fdisim_plant fdisim_control fdisim_diagnosis_api fdisim_sfdi fdisim_smac_fdi fdisim_mmae
         fdisim_runtime yaml-cpp ${CMAKE_DL_LIBS}
  PRIVATE fdisim_options)
