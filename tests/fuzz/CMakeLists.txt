# SPDX-License-Identifier: MIT
# libFuzzer targets (FDISIM_FUZZ=ON, Clang): the scenario, aircraft and campaign readers and a
# member's sample intake. Run by tools/run-fuzzers; every crash found becomes a unit test in the
# reader's own test folder.
function(fdisim_fuzz_target name source)
  add_executable(${name} ${source} fuzz_support.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} fdisim_options)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

fdisim_fuzz_target(fuzz_scenario fuzz_scenario.cpp fdisim_config)
fdisim_fuzz_target(fuzz_aircraft fuzz_aircraft.cpp fdisim_config)
fdisim_fuzz_target(fuzz_campaign fuzz_campaign.cpp fdisim_campaign)
fdisim_fuzz_target(fuzz_sample fuzz_sample.cpp fdisim_components fdisim_msgs_pubsub
                   fdisim_run_control_pubsub)
add_custom_target(fuzzers DEPENDS fuzz_scenario fuzz_aircraft fuzz_campaign fuzz_sample)
