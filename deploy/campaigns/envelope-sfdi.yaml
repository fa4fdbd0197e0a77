# SPDX-License-Identifier: MIT
# SFDI judged over its aircraft's envelope (issue 19): the deployed observer of
# sfdi-fault-free.yaml (KFI, deploy/sfdi/weights.txt) flown at 24-36 m/s and 50-300 m, in still
# air or light or moderate Dryden turbulence, 60-600 s long, with 1-3 sensor faults per flight
# (gyro, accelerometer and air-data biases, both signs, each held 6-10 s, one after the
# other), its own model 5 % off the truth's in every term. No scheme is tuned on it: a
# validation campaign (docs/CAMPAIGNS.md, Held-out discipline). Report:
# docs/validation/envelope-sfdi.md.
name: envelope-sfdi
purpose: validation
base: ../scenarios/sfdi-fault-free.yaml
runs: 600
seed: 190002
dispersions:
  seed: true
  trim: {airspeed_mps: [24, 36], altitude_m: [50, 300]}
  duration_s: [60, 600]
  wind: {intensity: [none, light, moderate]}
  faults_per_run: [1, 3]
  diagnoser_model_error: {relative: 0.05}
  faults:
    - {class: gyro-bias, targets: [p, q, r], kind: bias, magnitude: [1, 8], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
    - {class: accel-bias, targets: [ax, ay, az], kind: bias, magnitude: [0.5, 5], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
    - {class: airdata-bias, targets: [airspeed, alpha, beta], kind: bias, magnitude: [1, 6], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
cells:
  by: [airspeed_mps, turbulence]
  airspeed_mps: [24, 28, 32, 36]
# The paper's claims for its Table 4 faults (README "SFDI"): no false alarm over 1800 s, every
# fault detected and isolated within 3 s (Table 4: 0.5-2.4 s measured for its 5 deg/s and
# 5 m/s^2 faults, 1.1-6.5 s in the paper).
criteria:
  - {class: all, max_false_alarms_per_hour: 1, max_misisolations: 0, min_detection_rate: 0.95,
     min_correct_isolation_rate: 0.95, p95_detection_s: 3, p95_isolation_s: 3, p95_removal_s: 5}
