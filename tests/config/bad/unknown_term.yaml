# SPDX-License-Identifier: MIT
# A coefficient term that does not exist (line 14).
name: tiny
mass_kg: 10.0
inertia_kgm2:
  - [2.0, 0.0, 0.1]
  - [0.0, 8.0, 0.0]
  - [0.1, 0.0, 9.0]
wing_area_m2: 1.0
span_m: 2.0
chord_m: 0.5
coefficients:
  CZ: {alpha: -3.0}
  Cm: {alfa: -0.5}
actuator_defaults:
  min_deg: -20.0
  max_deg: 20.0
surfaces:
  - {name: elevator, group: elevator, dCm: -0.5}
