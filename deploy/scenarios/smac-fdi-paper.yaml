# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015) section 4: 30 m/s straight and level at 100 m, Table 1 sensor noise,
# the diagnoser at 50 Hz with its torques underestimated by 25 % (torque_factor 0.75), no
# wind, five stuck surfaces one after the other, each released after 30 s.
# The paper does not give its flight controller. This test bed's yaw loop is stiffened (a
# controller choice, README "SMAC-FDI", "The yaw loop"): a sideslip term from the lateral
# accelerometer (0.03, filtered 0.05 s) and a yaw damper x5, so that a stuck rudder's
# command/position gap opens within ~0.25 s and the rudder is detected within the paper's 1 s
# (with the default loop, smac-fdi-paper-default-loop, 3.3-5.9 s). That loop's rudder command
# is noisy (1.7 deg sd): the rudder's health test is run at 2 Hz, where the loop answers the
# excitation most, with the coherent AHE detector (Eq. 17's argument demodulated at the
# excitation instead of rectified), f_i3 0.1 Hz and a 3 s test; the other groups keep the
# paper's AHE at 1 Hz. Tuned with `smac_fdi_lambda 10 0.1 2 '{gains}' 0.05 2 4 coherent`
# (lambda 4 steps, signal gain 0.5; threshold 0.0129 between healthy max 0.0091 and stuck
# min 0.0167), checked in forced tests of every surface (smac_fdi_forced_tests).
# Seeds 1-50 (250 faults): detection <= 0.88 s, isolation <= 3.46 s but for one elevator1 at
# 4.72 s (as with the default loop), removal <= 1.94 s but for one rudder at 2.08 s, no false
# alarm, none misisolated.
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
name: smac-fdi-paper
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
      preset: loop      # the figures below; the default preset (robust) is judged in the envelope
      torque_factor: 0.75
      # The yaw group's residual threshold (default 0.012): this loop answers aileron and
      # elevator faults with more yaw, and 0.012 sent 6 of 160 of them to the 3 s rudder test
      # first (isolation ~6 s; seeds 11-50); 0.016-0.025 give the same results over seeds 1-50.
      axis_threshold_radps: [0.03, 0.03, 0.02]
      rudder: {excitation_frequency_hz: 2, ahe_f3_hz: 0.1, test_s: 3.0, ahe_detector: coherent,
               lambda_steps: 4, signal_gain: 0.5, lambda_threshold_rad: 0.0129}
