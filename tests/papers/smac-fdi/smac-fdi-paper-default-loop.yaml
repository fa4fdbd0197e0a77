# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015) section 4: 30 m/s straight and level at 100 m, Table 1 sensor noise,
# the diagnoser at 50 Hz with its torques underestimated by 25 % (torque_factor 0.75), no
# wind, five stuck surfaces one after the other, each released after 30 s.
# With this test bed's default autopilot (smac-fdi-paper flies a stiffer yaw loop): the rudder
# is detected in 3.3-5.9 s, not the paper's 1 s (README "SMAC-FDI", "Why the rudder is slow").
# The base of smac-fdi-wind.yaml, and so of every other file here.
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
name: smac-fdi-paper-default-loop
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 300
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}   # Table 1
  autopilot: {}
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
    params: {preset: loop, torque_factor: 0.75}
