# SPDX-License-Identifier: MIT
# sub/observer.yaml's aircraft and diagnoser, named from sub/.
base: sub/observer.yaml
name: on-observer
duration_s: 20
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
faults: []
