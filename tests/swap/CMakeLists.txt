# SPDX-License-Identifier: MIT
# Swapping diagnosers: the membership schedule (unit), scheduled swaps and replays in one
# process (e2e); the launched swaps and `fdisim ctl` are in tests/dds.
fdisim_add_test(swap_membership SOURCES test_membership.cpp LIBS fdisim_runtime LABELS unit)
fdisim_add_test(swap_run SOURCES test_swap_run.cpp LIBS fdisim_harness LABELS e2e)
