# SPDX-License-Identifier: MIT
# The tuning campaign of EMMAE's `robust` preset (issue 22; docs/CAMPAIGNS.md, Held-out
# discipline): the set-up of envelope-emmae.yaml (Rupp's aircraft with aileron2 and rudder2,
# open loop under the thesis's test inputs) with its own seed and small: 60 s flights in still
# air or light Dryden turbulence, one lock-in-place or jump (stuck at 5-10 deg) at 3-8 s, or no
# fault. The presets are compared side by side. Tune here and on hand-made scenarios; judge on
# envelope-emmae.yaml (held out from this file).
name: tuning-emmae
purpose: tuning
base: ../scenarios/emmae-aileron2-lock.yaml
runs: 24
seed: 290004
dispersions:
  seed: true
  trim: {airspeed_mps: [34, 43], altitude_m: [50, 300]}
  duration_s: 60
  wind: {intensity: [none, light]}
  faults:
    - {class: aileron-lock, targets: [aileron, aileron2], kind: lock_in_place, start_s: [3, 8]}
    - {class: rudder-lock, targets: [rudder, rudder2], kind: lock_in_place, start_s: [3, 8]}
    - {class: aileron-jump, targets: [aileron, aileron2], kind: stuck, magnitude: [5, 10], random_sign: true, start_s: [3, 8]}
    - {class: fault-free, kind: none}
diagnosers:
  - {name: paper, kind: emmae, rate_hz: 200, params: {preset: paper, actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}}
  - {name: robust, kind: emmae, rate_hz: 200, params: {actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}}
cells:
  by: [turbulence]
criteria:
  - {class: all, max_false_alarms_per_hour: 1, max_misisolations: 0, min_correct_isolation_rate: 0.95,
     p95_isolation_s: 2, min_isolated_share: 0.95}
