# SPDX-License-Identifier: MIT
# Flags every fdisim target gets. Determinism: no -ffast-math, no FMA contraction (so results
# do not depend on -march), and Eigen kept scalar so that reduction order is fixed by source.
add_library(fdisim_options INTERFACE)
target_compile_options(fdisim_options INTERFACE
  -Wall -Wextra -Wpedantic
  -ffp-contract=off -fno-fast-math)
target_compile_definitions(fdisim_options INTERFACE EIGEN_DONT_VECTORIZE EIGEN_MAX_ALIGN_BYTES=0)
target_include_directories(fdisim_options INTERFACE ${PROJECT_SOURCE_DIR})
