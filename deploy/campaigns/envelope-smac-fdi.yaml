# SPDX-License-Identifier: MIT
# SMAC-FDI judged over its aircraft's envelope (issue 19): the committed paper scenario's flight
# (smac-fdi-paper.yaml: its aircraft, its loop), with SMAC-FDI's default preset (`robust`,
# issue 20; the scenario itself names `loop`), flown at 24-36 m/s and 50-300 m, in still
# air or light or moderate Dryden turbulence, 60-600 s long, with 1-3 stuck surfaces per flight
# (0.5 deg to 10 deg, both signs, each held 6-10 s, one after the other). No scheme is tuned on
# it: it is a validation campaign (docs/CAMPAIGNS.md, Held-out discipline); the robust preset
# was chosen on tuning-smac-fdi.yaml (seed 290001).
# Report: docs/validation/envelope-smac-fdi.md.
name: envelope-smac-fdi
purpose: validation
held_out_from: [tuning-smac-fdi.yaml]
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
# The base's diagnoser with the default preset: the scenario's own keys (its yaw loop's rudder
# test and yaw-group threshold) kept, no `preset:`.
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    params:
      torque_factor: 0.75
      axis_threshold_radps: [0.03, 0.03, 0.02]
      rudder: {excitation_frequency_hz: 2, ahe_f3_hz: 0.1, test_s: 3.0, ahe_detector: coherent,
               lambda_steps: 4, signal_gain: 0.5, lambda_threshold_rad: 0.0129}
# Issue 20, "What it must show", per turbulence level: no misisolation anywhere, the right
# surface isolated >= 90 % of the fault's time after its first isolation, removal within 2 s;
# calm air: no false alarm, isolated right >= 98 % within 4 s, detection within 1 s; light: no
# false alarm, 95 % within 8 s; moderate: <= 1 false alarm per hour, 90 %. The issue counts only
# faults of 1 deg or more for isolation; a criterion cannot select a magnitude, so the 0.5-1 deg
# faults count here too (docs/schemes/smac-fdi.md gives the >= 1 deg figures).
criteria:
  - {class: all, max_misisolations: 0, min_isolated_share: 0.9, p95_removal_s: 2}
  - {class: all, turbulence: [none], max_false_alarms_per_hour: 0, min_detection_rate: 0.95,
     min_correct_isolation_rate: 0.98, p95_detection_s: 1, p95_isolation_s: 4}
  - {class: all, turbulence: [light], max_false_alarms_per_hour: 0,
     min_correct_isolation_rate: 0.95, p95_isolation_s: 8}
  - {class: all, turbulence: [moderate], max_false_alarms_per_hour: 1,
     min_correct_isolation_rate: 0.90}
