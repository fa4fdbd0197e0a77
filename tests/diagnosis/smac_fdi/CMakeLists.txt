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
    test_smac_fdi.cpp
  LIBS ${SMAC_LIBS})

# The paper's Sec. 4 scenario and a fault-free run in the closed loop, no middleware.
fdisim_add_test(test_smac_fdi_e2e
  SOURCES test_smac_fdi_paper.cpp
  LIBS ${SMAC_LIBS}
  LABELS e2e)

# Tools, not tests: the AHE delay lambda found experimentally, and the cost of one step.
add_executable(smac_fdi_lambda smac_fdi_lambda.cpp)
target_link_libraries(smac_fdi_lambda PRIVATE ${SMAC_LIBS} fdisim_options)
target_compile_definitions(smac_fdi_lambda PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_smac_fdi bench_smac_fdi.cpp)
target_link_libraries(bench_smac_fdi PRIVATE ${SMAC_LIBS} fdisim_options)
target_compile_definitions(bench_smac_fdi PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Scratch: the paper scenario with its numbers printed (what the e2e test asserts).
add_executable(smac_fdi_paper_scenario smac_fdi_paper_scenario.cpp)
target_link_libraries(smac_fdi_paper_scenario PRIVATE ${SMAC_LIBS} fdisim_options)
target_compile_definitions(smac_fdi_paper_scenario PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
