# SPDX-License-Identifier: MIT
# Every actuator fault kind, one after another, each on a different surface and 30 s long,
# with 30 s of healthy flight between them for the autopilot (and a diagnoser) to settle.
# The schedule follows SMAC-FDI Section 4 (one surface at a time, [10, 40] s, [70, 100] s, ...).
# Fault kinds and their keys: docs/SCENARIO.md, Faults.
name: fault-catalogue
aircraft: ../aircraft/smac-fdi.yaml
duration_s: 430
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  # Lock-in-place at a given angle (Rupp Eq. 2.2 with a known u_bar; SMAC-FDI's 1 deg aileron).
  - {surface: aileron1, kind: stuck, angle_deg: 1.0, start_s: 10, end_s: 40}
  # Lock-in-place wherever the surface is when the fault begins (Rupp Eq. 2.2, u_bar unknown).
  - {surface: aileron2, kind: lock_in_place, start_s: 70, end_s: 100}
  # Disconnected from its actuator: no aerodynamic effect, trails back to 0 deg (SMAC-FDI sec. 4).
  - {surface: rudder, kind: floating, start_s: 130, end_s: 160}
  # Weakened: follows its command with 30 % of its aerodynamic effect.
  - {surface: elevator1, kind: loss_of_effectiveness, factor: 0.3, start_s: 190, end_s: 220}
  # Time-varying stuck position (Rupp sec. 4.3): a square wave 2 +- 2 deg with a 4 s period.
  - surface: elevator2
    kind: oscillating
    waveform: square
    amplitude_deg: 2.0
    offset_deg: 2.0
    period_s: 4.0
    start_s: 250
    end_s: 280
  # Runaway: the rudder runs to its -25 deg stop at its 200 deg/s rate limit and stays there.
  # (An aileron or elevator hard over at this speed is beyond what the autopilot recovers.)
  - {surface: rudder, kind: hard_over, to: min, start_s: 310, end_s: 340}
  # The sine form of the oscillating fault, 1 deg at 0.5 Hz around 0 (offset_deg defaults to 0).
  - surface: aileron2
    kind: oscillating
    waveform: sine
    amplitude_deg: 1.0
    period_s: 2.0
    start_s: 370
    end_s: 400
