# SPDX-License-Identifier: MIT
# Rupp sec. 2.3 / 5.2: rupp-straight-and-level.yaml with three redundant elevators of
# efficiencies 1.0, 0.9 and 1.1 (Eq. 2.63: B columns 153.153, 137.838, 168.468 = 1 : 0.9 : 1.1),
# at the MRAC set point of Eq. 2.63 (u = 67.72 m/s), 60 s. elevator2 locks in place at 20 s
# (Rupp Eq. 2.2, position unknown to the controller); the others keep the aircraft level (the
# autopilot's allocation). The base of the mrac-* files here.
base: rupp-straight-and-level.yaml
name: rupp-mrac-elevators
surfaces:                      # appended to the aircraft's surfaces (docs/SCENARIO.md)
  - {name: elevator2, clone_of: elevator, efficiency: 0.9}
  - {name: elevator3, clone_of: elevator, efficiency: 1.1}
duration_s: 60
initial:
  trim: {airspeed_mps: 67.72}
faults:
  - {surface: elevator2, kind: lock_in_place, start_s: 20}
