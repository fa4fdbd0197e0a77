# SPDX-License-Identifier: MIT
# SMAC-FDI judged over its aircraft's envelope (issue 19): the committed paper scenario
# (smac-fdi-paper.yaml: its loop, its tuned SMAC-FDI) flown at 24-36 m/s and 50-300 m, in still
# air or light or moderate Dryden turbulence, 60-600 s long, with 1-3 stuck surfaces per flight
# (0.5 deg to 10 deg, both signs, each held 6-10 s, one after the other). No scheme is tuned on
# it: it is a validation campaign (docs/CAMPAIGNS.md, Held-out discipline).
# Report: docs/validation/envelope-smac-fdi.md.
name: envelope-smac-fdi
purpose: validation
base: ../scenarios/smac-fdi-paper.yaml
runs: 600
seed: 190001
dispersions:
  seed: true                              # sensor noise and turbulence of each run
  trim: {airspeed_mps: [24, 36], altitude_m: [50, 300]}
  duration_s: [60, 600]
  wind: {intensity: [none, light, moderate]}
  faults_per_run: [1, 3]                  # windows of >= 20 s: start and duration count from each
  faults:
    # 0.5 deg to 10 deg (40 % of the +-25 deg travel) either way: the partner surface of the
    # group keeps room to trim against it over the whole envelope.
    - {class: aileron-stuck, targets: [aileron1, aileron2], kind: stuck, magnitude: [0.5, 10], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
    - {class: elevator-stuck, targets: [elevator1, elevator2], kind: stuck, magnitude: [0.5, 10], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
    - {class: rudder-stuck, targets: [rudder], kind: stuck, magnitude: [0.5, 10], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
cells:
  by: [airspeed_mps, turbulence]
  airspeed_mps: [24, 28, 32, 36]
# The paper's claims (README "SMAC-FDI"): detection within 1 s, isolation within ~3.5 s, no
# false alarm, none misisolated; and removal (the alarm cleared after the surface is freed).
criteria:
  - {class: all, max_false_alarms_per_hour: 1, max_misisolations: 0, min_detection_rate: 0.95,
     min_correct_isolation_rate: 0.95, min_isolated_share: 0.5, p95_detection_s: 1,
     p95_isolation_s: 3.5, p95_removal_s: 2.5}
