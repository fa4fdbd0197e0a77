# SPDX-License-Identifier: MIT
# Every scheme that flies on the SMAC-FDI aircraft (smac_fdi, sfdi, mmae, emmae) side by side on
# the same 30 s flights (all-schemes-base.yaml), over actuator and sensor fault classes in light
# or moderate Dryden turbulence. Report: docs/campaign-report/ (tools/regenerate-campaign-report).
name: all-schemes
base: all-schemes-base.yaml
runs: 240
seed: 2026
dispersions:
  seed: true                              # sensor noise and turbulence of each run
  wind: {intensity: [light, moderate]}
  model_uncertainty: [0.0, 0.1]           # SFDI's derivative error
  faults:
    - {class: aileron-stuck, targets: [aileron1, aileron2], kind: stuck, magnitude: [2, 5], random_sign: true, start_s: [12, 18]}
    - {class: elevator-stuck, targets: [elevator1, elevator2], kind: stuck, magnitude: [2, 5], random_sign: true, start_s: [12, 18]}
    - {class: rudder-stuck, targets: [rudder], kind: stuck, magnitude: [2, 5], random_sign: true, start_s: [12, 18]}
    - {class: surface-floating, targets: [aileron1, aileron2, elevator1, elevator2, rudder], kind: floating, start_s: [12, 18]}
    - {class: gyro-bias, targets: [p, q, r], kind: bias, magnitude: [3, 8], random_sign: true, start_s: [12, 18], duration_s: [6, 10]}
    - {class: gyro-drift, targets: [p, q, r], kind: drift, magnitude: [1, 3], random_sign: true, start_s: [12, 18]}
    - {class: accel-bias, targets: [ax, ay, az], kind: bias, magnitude: [2, 5], random_sign: true, start_s: [12, 18]}
    - {class: airdata-bias, targets: [airspeed, alpha, beta], kind: bias, magnitude: [3, 6], random_sign: true, start_s: [12, 18]}
    - {class: fault-free, kind: none}
