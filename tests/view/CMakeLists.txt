# SPDX-License-Identifier: MIT
# The live view and the run report (docs/VIEW.md): the reading of run directories (Catch2), and
# end to end (view_e2e.sh): the server's API against a recorded run with curl, the page in
# headless Chromium during a launched run, report.html, and a viewer never changing a number.
fdisim_add_test(view_unit SOURCES test_view.cpp LIBS fdisim_view LABELS unit)
target_include_directories(view_unit PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME view_e2e
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/view_e2e.sh $<TARGET_FILE:fdisim> ${PROJECT_SOURCE_DIR})
set_tests_properties(view_e2e PROPERTIES LABELS "e2e;dds" RESOURCE_LOCK fdisim_dds_host
  TIMEOUT 300)
