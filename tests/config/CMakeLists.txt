# SPDX-License-Identifier: MIT
# Configuration readers; bad inputs are fixture files in bad/ (scenarios on bases: base/) so
# that their line numbers hold.
fdisim_add_test(test_config
  SOURCES test_yaml_reader.cpp test_aircraft_file.cpp test_scenario_file.cpp
    test_scenario_sensor_faults.cpp test_scenario_base.cpp test_scenario_table.cpp
    test_field_tables.cpp test_rate_checks.cpp test_scenario_lists.cpp test_scenario_diff.cpp
  LIBS fdisim_config)
