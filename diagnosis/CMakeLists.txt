# SPDX-License-Identifier: MIT
# FDI schemes, one subfolder and one library each. Eigen and plant/ value types only: no
# target here may link Fast DDS, Fast CDR or the generated message types.

# The step contract shared by every scheme (header only).
add_library(fdisim_diagnosis_api INTERFACE)
target_link_libraries(fdisim_diagnosis_api INTERFACE fdisim_plant)

add_subdirectory(mmae)
add_subdirectory(sfdi)
add_subdirectory(smac_fdi)
