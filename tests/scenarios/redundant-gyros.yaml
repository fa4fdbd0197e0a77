# SPDX-License-Identifier: MIT
# Rupp sec. 3.5 / 4.3: two roll-rate and two yaw-rate gyros. The redundant gyros p2 and r2 have
# their own noise streams; the faults hit them (the autopilot flies on the primary ones).
#  - Rupp sec. 4.3, Fig. 39: from 4.5 s the roll-rate sensor emits h_f(t) = 0.5 + 0.5 sin(2t)
#    rad/s, uncorrelated with the true rate (Rupp Eq. 4.4 with y_bar = h_f: mode replace).
#    0.5 rad/s = 28.64788975654116 deg/s (file units are deg/s for gyros).
#  - Rupp sec. 3.4: the second yaw-rate gyro fails hard (white noise only) from 30 s.
name: redundant-gyros
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 60
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors:
    noise: true
    extra:
      - {name: p2, channel: p}                # sigma: the primary gyro's (4.58 deg/s)
      - {name: r2, channel: r, sigma: 2.0}    # a better gyro, 2 deg/s
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {sensor: p2, kind: signal, mode: replace, offset: 28.64788975654116,
     amplitude: 28.64788975654116, frequency_radps: 2.0, start_s: 4.5}
  - {sensor: r2, kind: hard_failure, sigma: 4.58, start_s: 30}
