# SPDX-License-Identifier: MIT
# An external diagnoser in C with Debian's Cyclone DDS 0.10 (docs/PROTOCOL.md): its types are
# generated from idl/ by Cyclone's idlc at build time (never committed). It links nothing of
# fdisim and not Fast DDS. deploy/setup.sh installs cyclonedds-dev and cyclonedds-tools (idlc);
# without them the example and its test are skipped, with a message here.
find_package(CycloneDDS 0.10 CONFIG QUIET)
if(NOT CycloneDDS_FOUND)
  message(STATUS "Cyclone DDS not found: examples/cyclone_diagnoser and its test are not built "
    "(deploy/setup.sh installs cyclonedds-dev cyclonedds-tools)")
  return()
endif()
enable_language(C)
idlc_generate(TARGET fdisim_cyclone_types
  FILES ${PROJECT_SOURCE_DIR}/idl/fdisim_msgs.idl ${PROJECT_SOURCE_DIR}/idl/fdisim_diagnosis.idl
        ${PROJECT_SOURCE_DIR}/idl/fdisim_run_control.idl
  INCLUDES ${PROJECT_SOURCE_DIR}/idl)
add_executable(fdisim_example_cyclone_diagnoser cyclone_diagnoser.c)
set_target_properties(fdisim_example_cyclone_diagnoser PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_compile_options(fdisim_example_cyclone_diagnoser PRIVATE -Wall -Wextra)
target_link_libraries(fdisim_example_cyclone_diagnoser PRIVATE fdisim_cyclone_types CycloneDDS::ddsc m)
