# SPDX-License-Identifier: MIT
# Configuration declared once: the field descriptors, enum name tables and presets each library
# declares beside its Params (header only, the standard library only: no YAML, no Eigen).
add_library(fdisim_fields INTERFACE)
target_include_directories(fdisim_fields INTERFACE ${PROJECT_SOURCE_DIR})
