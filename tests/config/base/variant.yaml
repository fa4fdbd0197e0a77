# SPDX-License-Identifier: MIT
# flight.yaml with another seed, one more sensor sigma and other faults.
base: flight.yaml
name: variant
seed: 4
components:
  sensors: {sigma: {accel_mps2: 0.2}}
faults:
  - {surface: aileron1, kind: stuck, angle_deg: 1.0, start_s: 5}
