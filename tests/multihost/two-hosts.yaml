# SPDX-License-Identifier: MIT
# The multi-host test (tests/multihost/multihost.sh): a short flight with a roll-gyro bias and a
# built-in diagnoser, so that "host" B runs the sensors and a diagnoser while "host" A runs the
# coordinator, plant, autopilot and recorder.
name: two-hosts
aircraft: ../../deploy/aircraft/smac-fdi.yaml
duration_s: 12
base_rate_hz: 200
seed: 7
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {sensor: p, kind: bias, value: 5, start_s: 4, end_s: 9}   # deg/s
diagnosers:
  - {name: sfdi, kind: sfdi,
     params: {preset: project, variant: kfi, weights: ../../deploy/sfdi/weights.txt, model_uncertainty: 0.05}}
