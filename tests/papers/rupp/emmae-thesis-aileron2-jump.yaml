# SPDX-License-Identifier: MIT
# emmae-aileron2-jump with the thesis's filters (model: thesis: Rupp A.8 normalised by A.9, outputs p p2 q r r2 u v w).
base: emmae-aileron2-jump.yaml
name: emmae-thesis-aileron2-jump
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, model: thesis, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
