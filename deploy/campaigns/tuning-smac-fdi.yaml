# SPDX-License-Identifier: MIT
# The tuning campaign of SMAC-FDI (issue 20): the same kind of flights as the envelope
# campaign (envelope-smac-fdi.yaml: 24-36 m/s, 50-300 m, calm, light or moderate Dryden
# turbulence, 1-3 stuck surfaces per flight, 0.5-10 deg either way), shorter and fewer, with
# its own seed. The robust preset's values were chosen on these runs (and on hand-made
# scenarios), never on the envelope campaign's (docs/CAMPAIGNS.md, Held-out discipline).
name: tuning-smac-fdi
purpose: tuning
base: ../scenarios/smac-fdi-paper.yaml
runs: 80
seed: 290001
dispersions:
  seed: true
  trim: {airspeed_mps: [24, 36], altitude_m: [50, 300]}
  duration_s: [60, 120]
  wind: {intensity: [none, light, moderate]}
  faults_per_run: [1, 3]
  faults:
    - {class: aileron-stuck, targets: [aileron1, aileron2], kind: stuck, magnitude: [0.5, 10], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
    - {class: elevator-stuck, targets: [elevator1, elevator2], kind: stuck, magnitude: [0.5, 10], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
    - {class: rudder-stuck, targets: [rudder], kind: stuck, magnitude: [0.5, 10], random_sign: true, start_s: [2, 4], duration_s: [6, 10]}
cells:
  by: [airspeed_mps, turbulence]
  airspeed_mps: [24, 28, 32, 36]
# The default preset (robust), as the envelope campaign judges it: the base's own keys kept.
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    params:
      torque_factor: 0.75
      axis_threshold_radps: [0.03, 0.03, 0.02]
      rudder: {excitation_frequency_hz: 2, ahe_f3_hz: 0.1, test_s: 3.0, ahe_detector: coherent,
               lambda_steps: 4, signal_gain: 0.5, lambda_threshold_rad: 0.0129}
criteria:
  - {class: all, max_false_alarms_per_hour: 1, max_misisolations: 0, min_detection_rate: 0.95,
     min_correct_isolation_rate: 0.95, min_isolated_share: 0.9, p95_detection_s: 1,
     p95_isolation_s: 4, p95_removal_s: 2}
