# SPDX-License-Identifier: MIT
# Names an aircraft file with a non-positive-definite inertia.
name: bad
aircraft: not_positive_definite.yaml
duration_s: 10
base_rate_hz: 200
seed: 1
components:
  plant: {substeps: 1}
  sensors: {noise: true}
faults: []
