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
  # Properties are set by a CTest include file that runs after the discovery script:
  # catch_discover_tests flattens PROPERTIES into one list, so "e2e;dds" passed there would read
  # as LABELS e2e plus a property named dds, and the lock below would be lost.
  catch_discover_tests(${name} TEST_PREFIX "${name}: " TEST_LIST ${name}_TESTS)
  set(lock "")
  if("dds" IN_LIST labels)
    set(lock " RESOURCE_LOCK fdisim_dds_host")
  endif()
  set(properties_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake)
  file(WRITE ${properties_file} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} "
    "PROPERTIES LABELS \"${labels}\"${lock})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${properties_file})
endfunction()

add_subdirectory(numerics)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(diagnosis)
add_subdirectory(config)
add_subdirectory(runtime)
add_subdirectory(wind)
add_subdirectory(harness)
add_subdirectory(dds)
add_subdirectory(examples)
add_subdirectory(multihost)

# cmake --install + find_package(fdisim) from a project of its own (tests/install_consumer).
add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/install_consumer
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run_test.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS e2e)
# The installed executables and data: run and launch from the prefix alone.
add_test(NAME install_executables COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/install_executables
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run_installed.cmake)
set_tests_properties(install_executables PROPERTIES LABELS "e2e;dds" RESOURCE_LOCK fdisim_dds_host)
add_subdirectory(campaign)
add_subdirectory(swap)
add_subdirectory(view)

# The layering rules (docs/ARCHITECTURE.md, Layers) over every source's #include lines.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.cmake)
set_tests_properties(layering PROPERTIES LABELS unit)
add_subdirectory(docs)

# Every scenario of the table (all that existed when the scenarios became files on bases) gives
# the fingerprint it gave then: all 71 rows, about a minute with two runs at a time.
add_test(NAME scenario_fingerprints
  COMMAND ${PROJECT_SOURCE_DIR}/tools/check-fingerprints --fdisim $<TARGET_FILE:fdisim> --jobs 2)
set_tests_properties(scenario_fingerprints PROPERTIES LABELS e2e PROCESSORS 2)
# The envelope ratchet (issue 19): the first 24 runs of each scheme's envelope campaign keep
# meeting every criterion tests/validation/<scheme>.met lists (about 30 s with two jobs).
add_test(NAME validation_ratchet
  COMMAND ${PROJECT_SOURCE_DIR}/tools/check-ratchet --fdisim $<TARGET_FILE:fdisim> --jobs 2)
set_tests_properties(validation_ratchet PROPERTIES LABELS e2e PROCESSORS 2)
