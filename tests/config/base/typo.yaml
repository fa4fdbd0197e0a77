# SPDX-License-Identifier: MIT
# A base with a mistake that shows only in the files on it: sensors' key `noize`.
name: typo
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 60
seed: 1
components:
  plant: {}
  sensors: {noize: true}
faults: []
