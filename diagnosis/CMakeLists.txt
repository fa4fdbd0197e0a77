# SPDX-License-Identifier: MIT
# FDI schemes, one subfolder and one library each. Eigen and plant/ value types only: no
# target here may link Fast DDS, Fast CDR or the generated message types.
add_subdirectory(sfdi)
