# SPDX-License-Identifier: MIT
# MRAC judged over its aircraft's envelope (issue 19's MRAC line, issue 23's "What it must
# show"): mrac-hold.yaml (Rupp's aircraft, three elevators of efficiencies 1.0 / 0.9 / 1.1, the
# MRAC with the default (robust) preset holding the trim pitch from Rupp's +50 % initial
# parameter error, noise-free as the thesis's figures) flown at 24-70 m/s and 50-300 m, in
# still air or light Dryden turbulence, 60-300 s long, with one or two failures of the
# elevator group one after the other, in every order, each locked in place or stuck at
# 0.5-10 deg of either sign (10 deg: what the weakest remaining elevator, 0.9 of the group, can
# still balance for the two others within its 25 deg), at any time of its half of the run.
# Every run is flown again with the plain autopilot (autopilot_twin) for the comparison. No
# law is tuned on it: a validation campaign (docs/CAMPAIGNS.md, Held-out discipline). Report:
# docs/validation/envelope-mrac.md.
name: envelope-mrac
purpose: validation
held_out_from: [tuning-mrac.yaml]
base: ../scenarios/mrac-hold.yaml
runs: 400
seed: 190005
autopilot_twin: true
dispersions:
  seed: true
  trim: {airspeed_mps: [24, 70], altitude_m: [50, 300]}
  duration_s: [60, 300]
  wind: {intensity: [none, light]}
  faults_per_run: [1, 2]
  faults:
    - {class: elevator-lock, targets: [elevator, elevator2, elevator3], kind: lock_in_place, start_s: [1, 25], persistent: true}
    - {class: elevator-stuck, targets: [elevator, elevator2, elevator3], kind: stuck, magnitude: [0.5, 10], random_sign: true, start_s: [1, 25], persistent: true}
cells:
  by: [airspeed_mps, turbulence]
  airspeed_mps: [24, 36, 48, 60, 70]
# Issue 23, "What it must show": no loss of control (|e| >= 0.1 rad at any time) in any run;
# from 5 s after each failure |e| within docs/schemes/mrac.md's criterion (0.01 A, A = 0.0873
# rad) in at least 95 % of the runs; MRAC not worse than the plain autopilot on rms and peak
# error in every run. The autopilot's losses are reported beside the MRAC's.
criteria:
  - {class: all, max_losses_of_control: 0}
  - {class: all, diagnosers: [mrac], min_beats_autopilot_share: 1}
  - {class: all, turbulence: [none], diagnosers: [mrac], p95_settled_error_rad: 0.000873}
  - {class: all, turbulence: [light], diagnosers: [mrac], p95_settled_error_rad: 0.000873}
