# SPDX-License-Identifier: MIT
# Rupp Fig. 15 on the project's nonlinear aircraft: three cloned elevators (efficiencies 1.0,
# 0.9, 1.1) driven by the MRAC with equal actuation, designed at build time from the
# linearised Rupp aircraft reduced to order two (balanced truncation, Eq. 2.68-2.69),
# G_m = 1/(s+1), Lambda = s+10 (Eq. 2.70 / 2.73), Gamma = 0.2 I, +50 % initial parameter error.
# Reference: pitch attitude step of 0.0873 rad (5 deg) above trim at 1 s; Eq. 2.73-2.75.
# Elevators 1 and 2 lock in place at 20 s and 40 s (Rupp Eq. 2.2, position unknown).
name: mrac-fig15
aircraft: ../aircraft/rupp.yaml
surfaces:
  - {name: elevator2, clone_of: elevator, efficiency: 0.9}
  - {name: elevator3, clone_of: elevator, efficiency: 1.1}
duration_s: 60
base_rate_hz: 200
seed: 1
initial:
  trim: {airspeed_mps: 67.72, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: false}     # Rupp's simulations are noise-free
  autopilot: {}               # throttle and lateral axes; the elevators follow the MRAC
  mrac: {reference: step, amplitude_rad: 0.0873, start_s: 1.0, omega_radps: 0.1,
         P_m_roots: [-1], Lambda_roots: [-10], reduce_order: 2, Gamma: 0.2, initial_error: 0.5}
  recorder: {rate_divider: 4}
faults:
  - {surface: elevator, kind: lock_in_place, start_s: 20}
  - {surface: elevator2, kind: lock_in_place, start_s: 40}
