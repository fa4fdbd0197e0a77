# SPDX-License-Identifier: MIT
fdisim_add_test(test_runtime
  SOURCES test_ports.cpp test_in_process_runner.cpp test_csv_writer.cpp test_fdi_scoring.cpp
    test_pitch_tracking.cpp
    test_run_directory.cpp test_sample_checks.cpp
  LIBS fdisim_run)

# End to end: whole scenarios in one process, and the `fdisim` command line.
fdisim_add_test(test_run
  SOURCES test_run_scenario.cpp test_cli.cpp test_diagnosers.cpp test_run_plant_fidelity.cpp
    test_wiring_as_data.cpp
  LIBS fdisim_run
  LABELS e2e)
add_dependencies(test_run fdisim)
target_compile_definitions(test_run PRIVATE FDISIM_EXE="$<TARGET_FILE:fdisim>")
