# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015) fault-free for 600 s in the turbulence of smac-fdi-wind.yaml (Dryden,
# W20 = 18.1 m/s) with the diagnoser of smac-fdi-wind-lockin.yaml (normalised detector, lock-in
# health evaluation, excitation 6 deg at 2.5 Hz; the same params): no alarm and no declaration.
# Its own file because the lock-in must be the active diagnoser: a shadow's excitation never
# reaches the plant, and an unexcited surface reads "stuck" (diagnosis/smac_fdi/README.md,
# Phase 8: that was the 249.40 s declaration at seed 17 when it ran as a shadow).
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
name: smac-fdi-fault-free-turbulence-lockin
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 600
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}   # Table 1
  autopilot: {}
  recorder: {rate_divider: 4}
faults: []
wind:
  dryden: {wind_speed_20ft_mps: 18.1}
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    params: {torque_factor: 0.75, normalized: true, norm_threshold: 6.5, arm_s: 10,
             health: lock_in, excitation_amplitude_deg: 6, excitation_frequency_hz: 2.5,
             abort_s: 10, release_fraction: 0.8, air_filter_hz: 0, norm_learn_hz: 0.001,
             norm_average_s: 10}
