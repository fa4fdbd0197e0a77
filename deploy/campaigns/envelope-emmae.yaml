# SPDX-License-Identifier: MIT
# EMMAE judged over its aircraft's envelope (issue 19): the thesis set-up of
# emmae-aileron2-lock.yaml (Rupp's aircraft with its redundant aileron2 and rudder2, open loop
# under the thesis's test inputs, the bank of emmae at 200 Hz) flown at 34-43 m/s (Rupp's set
# point 38.4 m/s +- 12 %) and 50-300 m, in still air or light or moderate Dryden turbulence,
# 10-60 s long, with one actuator locked in place at 3-8 s until the end. No scheme is tuned
# on it: a validation campaign (docs/CAMPAIGNS.md, Held-out discipline). Report:
# docs/validation/envelope-emmae.md.
name: envelope-emmae
purpose: validation
held_out_from: [tuning-emmae.yaml]
base: ../scenarios/emmae-aileron2-lock.yaml
runs: 400
seed: 190003
# The kind's default preset (`robust`, issue 22) on the base's flights; the base scenario itself
# runs `preset: paper` (the thesis).
diagnosers:
  - {name: emmae, kind: emmae, rate_hz: 200, params: {actuators: [aileron, aileron2, rudder, rudder2], sensors: [p, p2, r, r2]}}
dispersions:
  seed: true
  trim: {airspeed_mps: [34, 43], altitude_m: [50, 300]}
  duration_s: [10, 60]
  wind: {intensity: [none, light, moderate]}
  faults:
    - {class: aileron-lock, targets: [aileron, aileron2], kind: lock_in_place, start_s: [3, 8]}
    - {class: rudder-lock, targets: [rudder, rudder2], kind: lock_in_place, start_s: [3, 8]}
    - {class: fault-free, kind: none, weight: 0.5}
cells:
  by: [airspeed_mps, turbulence]
  airspeed_mps: [34, 37, 40, 43]
# Issue 22, "What it must show": a lock-in-place isolated within 2 s and its target isolated for
# at least 95 % of the fault's time; no false alarm in still air; in light turbulence at most 1
# per flight hour and under 1 % of the fault-free time in alarm. The issue asks the isolation
# figures in calm air and light turbulence; moderate cells are judged on false alarms only.
criteria:
  - {class: all, turbulence: [none, light], max_misisolations: 0, min_detection_rate: 0.95,
     min_correct_isolation_rate: 0.95, p95_isolation_s: 2, min_isolated_share: 0.95}
  - {class: all, turbulence: [none], max_false_alarms_per_hour: 0}
  - {class: all, turbulence: [light], max_false_alarms_per_hour: 1, max_alarm_share: 0.01}
  - {class: all, turbulence: [moderate], max_false_alarms_per_hour: 1}
