# SPDX-License-Identifier: MIT
fdisim_add_test(test_plant
  SOURCES
    actuator_test.cpp
    aircraft_model_test.cpp
    aircraft_params_test.cpp
    linearize_test.cpp
    random_test.cpp
    rigid_body_test.cpp
    sensor_suite_test.cpp
    sensor_fault_test.cpp
    plant_integrity_test.cpp
    plant_wind_test.cpp
    rupp_aircraft_test.cpp
    surface_fault_test.cpp
    trim_test.cpp
  LIBS fdisim_plant fdisim_config)
