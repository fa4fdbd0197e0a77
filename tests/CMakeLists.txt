# SPDX-License-Identifier: MIT
# Unit tests per layer (no DDS) and end-to-end tests of `fdisim run`.
# fdisim_add_test(<name> SOURCES ... LIBS ... [LABELS ...]) registers every Catch2 test case.
function(fdisim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} Catch2::Catch2WithMain fdisim_options)
  target_compile_definitions(${name} PRIVATE
    FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FDISIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  # Launched runs share the host's shared memory and two cores: run them one at a time, or a
  # loaded machine turns their timeouts into failures.
  if("dds" IN_LIST labels)
    catch_discover_tests(${name} TEST_PREFIX "${name}: "
      PROPERTIES LABELS "${labels}" RESOURCE_LOCK fdisim_dds_host)
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS "${labels}")
  endif()
endfunction()

add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(diagnosis)
add_subdirectory(config)
add_subdirectory(runtime)
add_subdirectory(wind)
add_subdirectory(harness)
add_subdirectory(dds)
add_subdirectory(examples)
add_subdirectory(swap)
