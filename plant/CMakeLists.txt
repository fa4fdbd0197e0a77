# SPDX-License-Identifier: MIT
# The truth plant: aircraft dynamics with actuators and their faults, sensors and their
# faults, the wind it flies through. Depends on model/ and numerics/ only (never on DDS).
add_library(fdisim_plant STATIC
  actuator.cpp
  aircraft_plant.cpp
  fault_events.cpp
  plant_integrity.cpp
  sensor_suite.cpp)
target_link_libraries(fdisim_plant PUBLIC fdisim_model PRIVATE fdisim_options)
