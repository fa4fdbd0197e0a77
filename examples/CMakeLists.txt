# SPDX-License-Identifier: MIT
# Examples of extending fdisim from outside its source tree (docs/EXTENDING.md).
add_subdirectory(residual_threshold)
add_subdirectory(external_diagnoser)
add_subdirectory(cyclone_diagnoser)
