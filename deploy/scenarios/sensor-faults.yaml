# SPDX-License-Identifier: MIT
# Every sensor fault kind, one after another on different channels, 20 s each with 20 s of
# healthy flight between them. Magnitudes in the channel's file units (docs/SCENARIO.md,
# Sensor faults): deg/s for gyros, m/s^2 for accelerometers, m/s airspeed, deg for alpha,
# beta and attitude, m for altitude. Sizes follow the SFDI paper (sec. 4, Table 3).
name: sensor-faults
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 240
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  # SFDI Fig. 8-9: a 5 deg/s bias step on the roll-rate gyro.
  - {sensor: p, kind: bias, value: 5.0, start_s: 10, end_s: 30}
  # SFDI Fig. 3: a slow drift of 2 deg/s per second on p.
  - {sensor: p, kind: drift, rate: 2.0, start_s: 50, end_s: 70}
  # SFDI Fig. 4: a 1 m/s^2 bias step on the normal accelerometer.
  - {sensor: az, kind: bias, value: 1.0, start_s: 50, end_s: 70}
  # The angle-of-attack vane freezes at its last reading. (A frozen pitot at its last noisy
  # reading, sigma 5 m/s, makes the autopilot's airspeed hold fly the aircraft near a stall.)
  - {sensor: alpha, kind: stuck, start_s: 90, end_s: 110}
  # Rupp sec. 3.4: a hard failure, the yaw-rate gyro outputs zero-mean white noise only.
  - {sensor: r, kind: hard_failure, sigma: 4.6, start_s: 130, end_s: 150}
  # An additive signal, 0.5 + 0.5 sin(2 t) m/s^2 on the longitudinal accelerometer.
  - {sensor: ax, kind: signal, offset: 0.5, amplitude: 0.5, frequency_radps: 2.0,
     start_s: 170, end_s: 190}
  # An altitude drift of 0.5 m/s that never ends (the autopilot follows it down).
  - {sensor: altitude, kind: drift, rate: 0.5, start_s: 210}
