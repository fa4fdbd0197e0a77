# SPDX-License-Identifier: MIT
# The application: the in-process run and its files, the test harness, campaigns, plots
# and the command line.

# Build facts for the manifest.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE FDISIM_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT FDISIM_GIT_COMMIT)
  set(FDISIM_GIT_COMMIT unknown)
endif()
configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/app/version.h @ONLY)
add_library(fdisim_version INTERFACE)
target_include_directories(fdisim_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

# A run: the run directory, its files, and the in-process run of a scenario.
add_library(fdisim_run STATIC
  run/run_directory.cpp
  run/output_estimate.cpp
  run/run_files.cpp
  run/scores.cpp
  run/simulation.cpp)
target_link_libraries(fdisim_run
  PUBLIC fdisim_components
  PRIVATE fdisim_options fdisim_version nlohmann_json::nlohmann_json)

# The test harness for users' integration tests (docs/EXTENDING.md).
add_library(fdisim_harness STATIC harness/harness.cpp)
target_link_libraries(fdisim_harness PUBLIC fdisim_run PRIVATE fdisim_options)

# Monte Carlo campaigns: campaign file, draws, in-process runner pool, SQLite results, report
# (docs/CAMPAIGNS.md). No DDS.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
add_library(fdisim_campaign STATIC
  campaign/campaign_file.cpp
  campaign/campaign_envelope.cpp
  campaign/campaign_criteria.cpp
  campaign/diagnoser_model_error.cpp
  campaign/campaign_draw.cpp
  campaign/campaign_db.cpp
  campaign/campaign_runner.cpp
  campaign/campaign_report.cpp
  campaign/envelope_report.cpp
  campaign/envelope_heat_maps.cpp)
target_link_libraries(fdisim_campaign
  PUBLIC fdisim_run SQLite::SQLite3 Threads::Threads PRIVATE fdisim_options)

# Figures of a run directory (gnuplot draws them from the CSVs).
add_library(fdisim_plot STATIC
  plot/gnuplot_figure.cpp
  plot/run_plots.cpp)
target_link_libraries(fdisim_plot PUBLIC fdisim_config PRIVATE fdisim_options)

# The live web view and the one-file report of a run (docs/VIEW.md): cpp-httplib (Debian's
# libcpp-httplib-dev, built as a shared library there) serves 127.0.0.1; the page (app/view/web) draws with uPlot,
# which deploy/setup.sh installs from npm into app/view/web/node_modules.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(fdisim_view STATIC
  view/run_source.cpp
  view/view_server.cpp
  view/live_viewer.cpp
  view/run_report.cpp)
target_link_libraries(fdisim_view
  PUBLIC fdisim_run Threads::Threads
  PRIVATE PkgConfig::CPPHTTPLIB fdisim_options nlohmann_json::nlohmann_json)
target_compile_definitions(fdisim_view PRIVATE FDISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(cli)
