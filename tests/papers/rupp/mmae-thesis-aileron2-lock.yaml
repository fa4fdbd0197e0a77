# SPDX-License-Identifier: MIT
# mmae-aileron2-lock with the thesis's filters (model: thesis: Rupp A.8 normalised by A.9, outputs p p2 q r r2 u v w).
base: mmae-aileron2-lock.yaml
name: mmae-thesis-aileron2-lock
diagnosers:
  - name: mmae
    kind: mmae
    rate_hz: 200
    params: {preset: paper, model: thesis, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
