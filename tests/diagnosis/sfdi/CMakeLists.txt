# SPDX-License-Identifier: MIT
fdisim_add_test(test_sfdi
  SOURCES
    decision_test.cpp
    observer_test.cpp
  LIBS fdisim_sfdi fdisim_plant fdisim_config)

fdisim_add_test(test_sfdi_e2e
  SOURCES
    table4_test.cpp
  LIBS fdisim_sfdi fdisim_control fdisim_plant fdisim_config
  LABELS e2e)

# Research probes (-DFDISIM_BUILD_PROBES=ON): the threshold tuning of SFDI Sec. 5.1 (also
# `fdisim sfdi-tune`) and the experiments.
if(FDISIM_BUILD_PROBES)
add_executable(sfdi_tune sfdi_tune.cpp)
target_link_libraries(sfdi_tune PRIVATE fdisim_sfdi fdisim_control fdisim_plant fdisim_config fdisim_options)
target_compile_definitions(sfdi_tune PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(sfdi_experiments sfdi_experiments.cpp)
target_link_libraries(sfdi_experiments PRIVATE fdisim_sfdi fdisim_control fdisim_plant fdisim_config fdisim_options)
target_compile_definitions(sfdi_experiments PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

fdisim_add_test(test_sfdi_kind
  SOURCES sfdi_kind_test.cpp
  LIBS fdisim_config fdisim_plant)

fdisim_add_test(test_sfdi_scenarios
  SOURCES sfdi_scenarios_test.cpp
  LIBS fdisim_harness
  LABELS e2e)

fdisim_add_test(test_sfdi_tune
  SOURCES sfdi_tune_test.cpp ${PROJECT_SOURCE_DIR}/app/cli/sfdi_tune_command.cpp
  LIBS fdisim_harness CLI11::CLI11
  LABELS e2e)
