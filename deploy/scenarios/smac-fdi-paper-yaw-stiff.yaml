# SPDX-License-Identifier: MIT
# smac-fdi-paper with the stiffest yaw loop of the phase-5 trade-off (an option of the test bed,
# not the paper's: the paper does not give its autopilot): a proportional sideslip term from the
# lateral accelerometer (0.03, filtered 0.05 s) and a yaw damper x5. A stuck rudder's
# command/position gap opens within ~0.25 s. This loop's rudder command carries 1.7 deg of noise
# (sd), about the excitation's amplitude, and at the paper's 1 Hz Eq. 17's Lambda of a healthy
# rudder reaches a stuck one's; the rudder is excited at 2 Hz instead (a per-group option; the
# other groups keep the paper's 1 Hz), where the loop answers with twice the excitation
# (smac_fdi_yaw_response), and its Lambda is smoothed at 0.1 Hz with a 3 s test. Tuned with
# `smac_fdi_lambda 5 0.1 2 '{gains}' 0.05 2 4` (lambda 4 steps, signal gain 0.15, threshold
# 0.0169 between healthy max 0.0149-0.0154 and stuck min 0.0190).
# Not a clean win: in a forced test in the loop a healthy rudder is declared in 2 of 162 tests at
# 2 Hz (1 Hz: 2 of 185), and this scenario never tests a healthy rudder.
# Measured, costs and the trade-off: README, SMAC-FDI, "The yaw loop".
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp.
name: smac-fdi-paper-yaw-stiff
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
    gains: {k_lateral_accel: 0.03, k_yaw_rate: 0.05, tau_lateral_accel_s: 0.05}   # defaults 0, 0.01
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
      rudder: {excitation_frequency_hz: 2, ahe_f3_hz: 0.1, test_s: 3.0,
               lambda_steps: 4, signal_gain: 0.15, lambda_threshold_rad: 0.0169}
