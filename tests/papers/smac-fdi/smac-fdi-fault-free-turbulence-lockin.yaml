# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015) fault-free for 600 s: smac-fdi-wind-lockin.yaml (its turbulence,
# Dryden W20 = 18.1 m/s, and its diagnoser: normalised detector, lock-in health evaluation,
# excitation 6 deg at 2.5 Hz) without the faults: no alarm and no declaration.
# Its own file because the lock-in must be the active diagnoser: a shadow's excitation never
# reaches the plant, and an unexcited surface reads "stuck" (diagnosis/smac_fdi/README.md,
# Phase 8: that was the 249.40 s declaration at seed 17 when it ran as a shadow).
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
base: smac-fdi-wind-lockin.yaml
name: smac-fdi-fault-free-turbulence-lockin
duration_s: 600
faults: []
