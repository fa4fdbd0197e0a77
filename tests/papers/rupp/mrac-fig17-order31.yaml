# SPDX-License-Identifier: MIT
# Issue 23: mrac-fig17.yaml (Rupp's sine, Lambda = s+10, Gamma = 0.2, +50 % initial error,
# the thesis's law) with the failures in the other order, elevator3 at 20 s, then elevator1 at
# 40 s, leaving elevator2 (efficiency 0.9), 120 s: the loop diverges (docs/schemes/mrac.md).
base: mrac-fig17.yaml
name: mrac-fig17-order31
duration_s: 120
faults:
  - {surface: elevator3, kind: lock_in_place, start_s: 20}
  - {surface: elevator, kind: lock_in_place, start_s: 40}
