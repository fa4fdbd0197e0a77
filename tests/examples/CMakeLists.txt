# SPDX-License-Identifier: MIT
# The examples of docs/EXTENDING.md, run through the fdisim executable.
fdisim_add_test(test_examples SOURCES test_example_plugin.cpp ../dds/process_fixture.cpp
  LIBS fdisim_dds nlohmann_json::nlohmann_json LABELS "e2e;dds")
add_dependencies(test_examples fdisim fdisim_example_residual_threshold)
target_compile_definitions(test_examples PRIVATE
  FDISIM_EXAMPLE_PLUGIN_DIR="$<TARGET_FILE_DIR:fdisim_example_residual_threshold>")
