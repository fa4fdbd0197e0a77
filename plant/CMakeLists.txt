# SPDX-License-Identifier: MIT
# Aircraft dynamics, actuators, sensors. Depends on Eigen only (never on DDS).
add_library(fdisim_plant STATIC
  actuator.cpp
  aircraft_model.cpp
  aircraft_params.cpp
  aircraft_plant.cpp
  dryden_filter.cpp
  fault_events.cpp
  linearize.cpp
  random.cpp
  rigid_body_state.cpp
  sensor_suite.cpp
  trim.cpp
  wind_model.cpp)
target_link_libraries(fdisim_plant PUBLIC Eigen3::Eigen fdisim_fields PRIVATE fdisim_options)
target_include_directories(fdisim_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fdisim_plant PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MAX_ALIGN_BYTES=0)
