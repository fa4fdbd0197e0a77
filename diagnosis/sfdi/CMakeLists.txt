# SPDX-License-Identifier: MIT
# SFDI observer (Ariola et al., AMCS 2015). Eigen and model/.
add_library(fdisim_sfdi STATIC
  decimator.cpp
  decision.cpp
  model_uncertainty.cpp
  observer_gain.cpp
  observer_model.cpp
  residual_baseline.cpp
  sfdi_config.cpp
  turbulence_noise.cpp
  sfdi_diagnoser.cpp
  sfdi_observer.cpp
  weight_tuner.cpp
  weights_file.cpp)
target_link_libraries(fdisim_sfdi PUBLIC fdisim_diagnosis_api fdisim_fields PRIVATE fdisim_options)
