# SPDX-License-Identifier: MIT
# For the launched-run tests: every extra topic a diagnoser would consume is in play without a
# diagnoser kind (redundant sensors on redundant_sensor_readings, sensor faults on both the
# primary and a redundant channel, a surface fault, Dryden turbulence and a gust), 8 s long.
name: short-sensor-faults-wind
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 8
base_rate_hz: 200
seed: 3
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors:
    noise: true
    extra:
      - {name: p2, channel: p}
      - {name: r2, channel: r, sigma: 2.0}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {sensor: p, kind: bias, value: 5.0, start_s: 1, end_s: 4}
  - {sensor: r2, kind: hard_failure, sigma: 4.58, start_s: 2}
  - {surface: elevator1, kind: stuck, angle_deg: 2.0, start_s: 3, end_s: 6}
wind:
  constant_N_mps: [0.0, 5.0, 0.0]
  dryden: {intensity: moderate}
  gusts:
    - {amplitude_mps: [0.0, 7.5, 0.0], length_m: [60, 60, 60], start_s: 4,
       frame: ned, shape: full_cosine}
