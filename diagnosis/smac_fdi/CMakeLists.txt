# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015): residual generator, fault detector, excitation generator, actuator
# health evaluator, fault isolator, and the whole diagnoser. Eigen and model/ value types only.
add_library(fdisim_smac_fdi STATIC
  actuator_health_evaluator.cpp
  excitation_generator.cpp
  fault_detector.cpp
  fault_isolator.cpp
  lock_in_health_evaluator.cpp
  process_noise.cpp
  residual_generator.cpp
  response_test.cpp
  smac_fdi.cpp
  smac_fdi_diagnoser.cpp
  smac_fdi_setup.cpp
  turn_rate_model.cpp)
target_link_libraries(fdisim_smac_fdi PUBLIC fdisim_diagnosis_api fdisim_fields PRIVATE fdisim_options)
