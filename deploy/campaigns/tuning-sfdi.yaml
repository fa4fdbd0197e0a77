# SPDX-License-Identifier: MIT
# SFDI tuning campaign (issue 21, docs/CAMPAIGNS.md "Held-out discipline"): the flight draws of
# deploy/campaigns/envelope-sfdi.yaml (24-36 m/s, 50-300 m, none/light/moderate Dryden, 60-600 s,
# 1-3 sensor faults per flight, the diagnoser's model 5 % off) with its own seed and few runs.
# The robust preset's decision (release, disturbance level) was chosen on these runs and on
# hand-made scenarios; the envelope campaign, held out from this one, judges it.
name: tuning-sfdi
purpose: tuning
base: ../scenarios/sfdi-robust.yaml
runs: 60
seed: 290002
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
# The envelope campaign's criteria (issue 21).
criteria:
  - {class: all, max_false_alarms_per_hour: 1, max_misisolations: 0, p95_removal_s: 5}
  - {class: gyro-bias, min_detection_rate: 0.95, min_correct_isolation_rate: 0.95,
     p95_detection_s: 5.4, p95_isolation_s: 5.4}
  - {class: accel-bias, min_detection_rate: 0.95, min_correct_isolation_rate: 0.95,
     p95_detection_s: 7.8, p95_isolation_s: 7.8}
  - {class: airdata-bias, min_correct_isolation_rate: 0.95}
