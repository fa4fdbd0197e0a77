# SPDX-License-Identifier: MIT
fdisim_add_test(test_mmae
  SOURCES
    adapter_test.cpp
    bank_test.cpp
    failure_ekf_test.cpp
    jump_rule_test.cpp
    model_variants_test.cpp
    probabilities_test.cpp
    robust_test.cpp
  LIBS fdisim_mmae fdisim_plant)

# model: thesis of the kinds (Rupp A.8 on the simulator's aircraft).
fdisim_add_test(test_mmae_thesis_model
  SOURCES thesis_model_test.cpp
  LIBS fdisim_config fdisim_mmae fdisim_plant)

# The thesis experiments and the dual-failure bank on the linear truth (a few seconds each).
fdisim_add_test(test_mmae_e2e
  SOURCES
    hierarchy_test.cpp
    thesis_experiments_test.cpp
  LIBS fdisim_mmae fdisim_plant
  LABELS e2e)

# The thesis experiments as simulator scenarios (tests/papers/rupp/mmae-*, emmae-*).
fdisim_add_test(test_mmae_scenarios
  SOURCES scenarios_test.cpp
  LIBS fdisim_harness
  LABELS e2e)

# Cost per step of each bank (a benchmark command, not a test).
add_executable(bench_mmae bench_mmae.cpp)
target_link_libraries(bench_mmae PRIVATE fdisim_mmae fdisim_options)
