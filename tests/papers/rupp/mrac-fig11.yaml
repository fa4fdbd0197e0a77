# SPDX-License-Identifier: MIT
# Rupp Fig. 11 on the project's nonlinear aircraft: the three cloned elevators of
# rupp-mrac-elevators.yaml (efficiencies 1.0, 0.9, 1.1) driven by the MRAC with equal
# actuation, designed at build time from the linearised Rupp aircraft reduced to order two
# (balanced truncation, Eq. 2.68-2.69), G_m = 1/(s+1), Lambda = s+1 (Eq. 2.70 / 2.73),
# Gamma = 0.05 I, +50 % initial parameter error.
# Reference: pitch attitude step of 0.0873 rad (5 deg) above trim at 1 s; Gamma of Eq. 2.70.
# Elevators 1 and 2 lock in place at 20 s and 40 s (Rupp Eq. 2.2, position unknown).
# The base of mrac-fig13, -fig15 and -fig17.
base: rupp-mrac-elevators.yaml
name: mrac-fig11
components:
  sensors: {noise: false}     # Rupp's simulations are noise-free
  # The autopilot flies throttle and lateral axes; the elevators follow the MRAC.
  mrac: {reference: step, amplitude_rad: 0.0873, start_s: 1.0, omega_radps: 0.1,
         P_m_roots: [-1], Lambda_roots: [-1], reduce_order: 2, Gamma: 0.05, initial_error: 0.5,
         preset: thesis}   # Rupp's law as printed (the default is the robust preset)
faults:
  - {surface: elevator, kind: lock_in_place, start_s: 20}
  - {surface: elevator2, kind: lock_in_place, start_s: 40}
