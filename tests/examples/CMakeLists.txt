# SPDX-License-Identifier: MIT
# The examples of docs/EXTENDING.md, run through the fdisim executable.
fdisim_add_test(test_examples SOURCES test_example_plugin.cpp ../dds/process_fixture.cpp
  LIBS fdisim_dds nlohmann_json::nlohmann_json LABELS "e2e;dds")
add_dependencies(test_examples fdisim fdisim_example_residual_threshold)
target_compile_definitions(test_examples PRIVATE
  FDISIM_EXAMPLE_PLUGIN_DIR="$<TARGET_FILE_DIR:fdisim_example_residual_threshold>")
fdisim_add_test(test_external_diagnoser SOURCES test_external_diagnoser.cpp external_run.cpp
  ../dds/process_fixture.cpp
  LIBS fdisim_dds nlohmann_json::nlohmann_json LABELS "e2e;dds")
add_dependencies(test_external_diagnoser fdisim fdisim_example_external_diagnoser)
target_compile_definitions(test_external_diagnoser PRIVATE
  FDISIM_EXTERNAL_DIAGNOSER="$<TARGET_FILE:fdisim_example_external_diagnoser>")
fdisim_add_test(test_external_kind SOURCES test_external_kind.cpp LIBS fdisim_harness)
if(TARGET fdisim_example_cyclone_diagnoser)
  fdisim_add_test(test_cyclone_diagnoser SOURCES test_cyclone_diagnoser.cpp external_run.cpp
    ../dds/process_fixture.cpp
    LIBS fdisim_dds nlohmann_json::nlohmann_json LABELS "e2e;dds")
  add_dependencies(test_cyclone_diagnoser fdisim fdisim_example_external_diagnoser
    fdisim_example_cyclone_diagnoser)
  target_compile_definitions(test_cyclone_diagnoser PRIVATE
    FDISIM_EXTERNAL_DIAGNOSER="$<TARGET_FILE:fdisim_example_external_diagnoser>"
    FDISIM_CYCLONE_DIAGNOSER="$<TARGET_FILE:fdisim_example_cyclone_diagnoser>")
endif()
