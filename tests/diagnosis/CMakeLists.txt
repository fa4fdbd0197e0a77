# SPDX-License-Identifier: MIT
# Unit tests of the FDI schemes, one subfolder per scheme, without middleware.
add_subdirectory(mmae)
add_subdirectory(sfdi)
add_subdirectory(smac_fdi)
