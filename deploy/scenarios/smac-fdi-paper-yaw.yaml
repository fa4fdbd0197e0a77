# SPDX-License-Identifier: MIT
# smac-fdi-paper with a stiffer yaw loop (an option of the test bed, not the paper's: the paper
# does not give its autopilot). The same flight, faults, noise and diagnoser; the autopilot adds
# a proportional sideslip term from the lateral accelerometer and a stronger yaw damper, so a
# stuck rudder's command/position gap opens within ~0.5 s instead of growing at ~0.2 deg/s.
# The rudder's health test is re-tuned for this loop with smac_fdi_lambda (it reacts to the
# 1 Hz excitation with 1.5x its amplitude, smac_fdi_yaw_response): lambda 1 step, signal gain 0.3,
# threshold midway between healthy max 0.0124 and stuck min 0.0155 over 5 seeds).
# Measured, costs and the trade-off: README, SMAC-FDI, "The yaw loop".
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp.
name: smac-fdi-paper-yaw
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 300
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}   # Table 1
  autopilot:
    gains: {k_lateral_accel: 0.02, k_yaw_rate: 0.02}   # defaults 0 and 0.01
  recorder: {rate_divider: 4}
faults:
  - {surface: aileron1, kind: stuck, angle_deg: 1.0, start_s: 10, end_s: 40}
  - {surface: aileron2, kind: stuck, angle_deg: 1.0, start_s: 70, end_s: 100}
  - {surface: rudder, kind: stuck, angle_deg: -1.0, start_s: 130, end_s: 160}
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 190, end_s: 220}
  - {surface: elevator2, kind: stuck, angle_deg: 2.0, start_s: 250, end_s: 280}
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    params:
      torque_factor: 0.75
      rudder: {lambda_steps: 1, signal_gain: 0.3, lambda_threshold_rad: 0.0139}
