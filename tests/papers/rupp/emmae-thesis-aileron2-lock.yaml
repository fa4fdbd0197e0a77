# SPDX-License-Identifier: MIT
# emmae-aileron2-lock with the thesis's filters (model: thesis: Rupp A.8 normalised by A.9, outputs p p2 q r r2 u v w).
# EMMAE, Rupp Fig. 33-34: aileron 2 locks in place at 4.5 s, inputs 0.2618 sin t.
base: ../../../deploy/scenarios/emmae-aileron2-lock.yaml
name: emmae-thesis-aileron2-lock
diagnosers:
  - name: emmae
    kind: emmae
    rate_hz: 200
    params: {preset: paper, model: thesis, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}
