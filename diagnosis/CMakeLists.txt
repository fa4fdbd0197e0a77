# SPDX-License-Identifier: MIT
# FDI schemes, one subfolder and one library each. Their models come from model/ and
# numerics/: no target here may link plant/ (the truth), Fast DDS, Fast CDR or the generated
# message types (tests/layering checks the includes).

# The step contract shared by every scheme (header only).
add_library(fdisim_diagnosis_api INTERFACE)
target_link_libraries(fdisim_diagnosis_api INTERFACE fdisim_model)

add_subdirectory(mmae)
add_subdirectory(sfdi)
add_subdirectory(smac_fdi)
