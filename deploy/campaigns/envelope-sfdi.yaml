# SPDX-License-Identifier: MIT
# SFDI judged over its aircraft's envelope (issue 19): the default observer (preset robust,
# issue 21) of sfdi-robust.yaml (KFI, deploy/sfdi/weights-robust.txt) flown at 24-36 m/s and 50-300 m, in still
# air or light or moderate Dryden turbulence, 60-600 s long, with 1-3 sensor faults per flight
# (gyro, accelerometer and air-data biases, both signs, each held 6-10 s, one after the
# other), its own model 5 % off the truth's in every term. No scheme is tuned on it: a
# validation campaign (docs/CAMPAIGNS.md, Held-out discipline). Report:
# docs/validation/envelope-sfdi.md.
name: envelope-sfdi
purpose: validation
held_out_from: [tuning-sfdi.yaml]
base: ../scenarios/sfdi-robust.yaml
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
# Issue 21's "What it must show", as far as criteria can say it (they select a class and a
# turbulence level, not a magnitude): no false alarm in still air and light turbulence, at most
# 1 per flight hour in moderate (the issue's 1800 s flights are judged here on 60-600 s ones);
# every fault detected and
# isolated right, none misisolated; delays at most the paper's Table 4 plus 20 % (gyros 4.5 s
# -> 5.4 s, accelerometers 6.5 s -> 7.8 s); the air-data faults isolated right in 95 %; the
# alarm released within 5 s of the fault's end. The campaign's faults are biases of 1-8 deg/s,
# 0.5-5 m/s^2 and 1-6 m/s or deg, most smaller than Table 4's 5 deg/s and 5 m/s^2.
criteria:
  - {class: all, max_misisolations: 0, p95_removal_s: 5}
  - {class: all, turbulence: [none, light], max_false_alarms_per_hour: 0}
  - {class: all, turbulence: [moderate], max_false_alarms_per_hour: 1}
  - {class: gyro-bias, min_detection_rate: 0.95, min_correct_isolation_rate: 0.95,
     p95_detection_s: 5.4, p95_isolation_s: 5.4}
  - {class: accel-bias, min_detection_rate: 0.95, min_correct_isolation_rate: 0.95,
     p95_detection_s: 7.8, p95_isolation_s: 7.8}
  - {class: airdata-bias, min_correct_isolation_rate: 0.95}
