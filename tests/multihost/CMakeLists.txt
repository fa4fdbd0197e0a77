# SPDX-License-Identifier: MIT
# Several hosts on one machine: network namespaces and a veth pair made by the test itself
# (multihost.sh; needs root and iproute2, exits 77 = skipped without them). The fixture first
# removes the namespaces a killed earlier run left behind.
add_test(NAME multihost_leftovers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost.sh --clean)
set_tests_properties(multihost_leftovers PROPERTIES FIXTURES_SETUP multihost LABELS "e2e;dds"
  SKIP_RETURN_CODE 77)
set(cyclone "")
if(TARGET fdisim_example_cyclone_diagnoser)  # another vendor on the other host, too
  set(cyclone $<TARGET_FILE:fdisim_example_cyclone_diagnoser>
    ${PROJECT_SOURCE_DIR}/examples/external_diagnoser/scenario.yaml)
endif()
add_test(NAME multihost COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/multihost.sh $<TARGET_FILE:fdisim>
  ${CMAKE_CURRENT_SOURCE_DIR}/two-hosts.yaml ${CMAKE_CURRENT_BINARY_DIR}/work ${cyclone})
set_tests_properties(multihost PROPERTIES FIXTURES_REQUIRED multihost LABELS "e2e;dds"
  RESOURCE_LOCK fdisim_dds_host SKIP_RETURN_CODE 77 TIMEOUT 300)
