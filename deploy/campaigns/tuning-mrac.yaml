# SPDX-License-Identifier: MIT
# The tuning campaign of the MRAC's robust adaptation (issue 23; docs/CAMPAIGNS.md, Held-out
# discipline): mrac-hold.yaml (Rupp's aircraft with three elevators of efficiencies 1.0 / 0.9
# / 1.1, the MRAC holding the trim pitch from +50 % initial parameter error, no sensor noise)
# with its own seed and small: one or two failures of the elevator group in any order, each
# locked in place or stuck at +-0.5..8 deg, in still air or light Dryden turbulence, 24-68
# m/s, 60-300 s. Every run is flown a second time with the plain autopilot (autopilot_twin).
# Tune here and on hand-made scenarios; judge on envelope-mrac.yaml (held out from this file).
name: tuning-mrac
purpose: tuning
base: ../scenarios/mrac-hold.yaml
runs: 40
seed: 290005
autopilot_twin: true
dispersions:
  seed: true
  trim: {airspeed_mps: [24, 68], altitude_m: [50, 300]}
  duration_s: [60, 300]
  wind: {intensity: [none, light]}
  faults_per_run: [1, 2]
  faults:
    - {class: elevator-lock, targets: [elevator, elevator2, elevator3], kind: lock_in_place, start_s: [5, 20], persistent: true}
    - {class: elevator-stuck, targets: [elevator, elevator2, elevator3], kind: stuck, magnitude: [0.5, 8], random_sign: true, start_s: [5, 20], persistent: true}
cells:
  by: [turbulence]
# docs/schemes/mrac.md: from 5 s after each failure |e| < 0.01 A, A = 0.0873 rad.
criteria:
  - {class: all, max_losses_of_control: 0, min_beats_autopilot_share: 1, p95_settled_error_rad: 0.000873}
