# SPDX-License-Identifier: MIT
# mmae-rollrate-hard with the thesis's filters (model: thesis: Rupp A.8 normalised by A.9, outputs p p2 q r r2 u v w).
base: mmae-rollrate-hard.yaml
name: mmae-thesis-rollrate-hard
diagnosers:
  - name: mmae
    kind: mmae
    rate_hz: 200
    params: {preset: paper, model: thesis, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
