# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015) section 4 in wind: smac-fdi-paper-default-loop.yaml (30 m/s, Table 1
# noise, 50 Hz diagnoser, torques x 0.75, the five stuck surfaces, the default autopilot) with
# the turbulence below. The wind scenarios keep the default loop: the stiff yaw loop of
# smac-fdi-paper raises false alarms in turbulence (README "SMAC-FDI", "The yaw loop").
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
name: smac-fdi-wind
aircraft: ../aircraft/smac-fdi.yaml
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
    params: {torque_factor: 0.75}
# Sec. 4's wind: "a Dryden wind model ... gusts with velocities up to 25 % of the cruising
# speed" (7.5 m/s). Read as turbulence whose 3-sigma is 7.5 m/s on u and v: W20 = 18.1 m/s
# gives sigma_u = sigma_v = 2.5 m/s, sigma_w = 1.81 m/s at 100 m (docs/SCENARIO.md, wind).
wind:
  dryden: {wind_speed_20ft_mps: 18.1}
