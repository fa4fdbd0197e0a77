# SPDX-License-Identifier: MIT
set(SMAC_LIBS fdisim_smac_fdi fdisim_control fdisim_plant fdisim_config)

fdisim_add_test(test_smac_fdi
  SOURCES
    test_turn_rate_model.cpp
    test_process_noise.cpp
    test_residual_generator.cpp
    test_fault_detector.cpp
    test_excitation_generator.cpp
    test_actuator_health_evaluator.cpp
    test_fault_isolator.cpp
    test_lock_in_health_evaluator.cpp
    test_response_test.cpp
    test_smac_fdi.cpp
  LIBS ${SMAC_LIBS})

# The kind smac_fdi: its params reader and the adapter (no whole run).
fdisim_add_test(test_smac_fdi_kind
  SOURCES test_smac_fdi_kind.cpp
  LIBS ${SMAC_LIBS} fdisim_harness)

# The smac-fdi-* scenarios through the harness and the project's scorer.
fdisim_add_test(test_smac_fdi_e2e
  SOURCES test_smac_fdi_scenarios.cpp
  LIBS fdisim_harness
  LABELS e2e)

# The cost of one SMAC-FDI step (a benchmark command, not a test).
add_executable(bench_smac_fdi bench_smac_fdi.cpp)
target_link_libraries(bench_smac_fdi PRIVATE ${SMAC_LIBS} fdisim_options)
target_compile_definitions(bench_smac_fdi PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Research probes (-DFDISIM_BUILD_PROBES=ON): the AHE delay lambda found experimentally, ...
if(FDISIM_BUILD_PROBES)
add_executable(smac_fdi_lambda smac_fdi_lambda.cpp)
target_link_libraries(smac_fdi_lambda PRIVATE ${SMAC_LIBS} fdisim_options)
target_compile_definitions(smac_fdi_lambda PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")


# The smac-fdi scenarios over seeds, params replaceable (the README's measurements).
add_executable(smac_fdi_scenarios smac_fdi_scenarios.cpp)
target_link_libraries(smac_fdi_scenarios PRIVATE fdisim_harness fdisim_options)
target_compile_definitions(smac_fdi_scenarios PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# What the health evaluation sees in turbulence: Lambda, the excitation's footprint, lock-in.
add_executable(smac_fdi_lockin_probe smac_fdi_lockin_probe.cpp)
target_link_libraries(smac_fdi_lockin_probe PRIVATE ${SMAC_LIBS} fdisim_options)
target_compile_definitions(smac_fdi_lockin_probe PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The yaw loop against the rudder fault: gap, residual, handling and fault-free cost per gains.
add_executable(smac_fdi_yaw_probe smac_fdi_yaw_probe.cpp)
target_link_libraries(smac_fdi_yaw_probe PRIVATE fdisim_harness fdisim_options)
target_compile_definitions(smac_fdi_yaw_probe PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The loop's answer to a surface's excitation against frequency (gain, phase, the rest).
add_executable(smac_fdi_yaw_response smac_fdi_yaw_response.cpp)
target_link_libraries(smac_fdi_yaw_response PRIVATE ${SMAC_LIBS} fdisim_options)
target_compile_definitions(smac_fdi_yaw_response PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Every surface's health test in turn, healthy or with one stuck (the false-declaration rate).
add_executable(smac_fdi_forced_tests smac_fdi_forced_tests.cpp)
target_link_libraries(smac_fdi_forced_tests PRIVATE fdisim_harness fdisim_options)
target_compile_definitions(smac_fdi_forced_tests PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The tools' loop against the embedded run of smac-fdi-paper, sample for sample.
fdisim_add_test(test_smac_loop_matches_run
  SOURCES test_smac_loop_matches_run.cpp
  LIBS fdisim_harness ${SMAC_LIBS}
  LABELS e2e)
