# SPDX-License-Identifier: MIT
# The aircraft model: parameters, aerodynamics and 6-DOF equations, trim, linearisation,
# what its sensors measure, and the atmosphere (Dryden turbulence, gusts) it flies through.
# Used by plant/ (the truth), control/ and diagnosis/ (their own design models). Eigen only.
add_library(fdisim_model STATIC
  aircraft_model.cpp
  aircraft_params.cpp
  dryden_filter.cpp
  linearize.cpp
  rigid_body_state.cpp
  sensor_readings.cpp
  trim.cpp
  wind_model.cpp)
target_link_libraries(fdisim_model PUBLIC fdisim_numerics fdisim_fields PRIVATE fdisim_options)
