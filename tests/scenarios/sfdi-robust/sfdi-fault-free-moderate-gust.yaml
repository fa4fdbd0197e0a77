# SPDX-License-Identifier: MIT
# SFDI, issue 21: a fault-free 600 s flight at 30 m/s in moderate Dryden turbulence with the
# paper's discrete gust at 100 s (tests/scenarios/wind-gust-sfdi.yaml), the paper's own
# simulation condition, where the alarm latched on az.
base: ../../../deploy/scenarios/sfdi-robust.yaml
name: sfdi-fault-free-moderate-gust
duration_s: 600
seed: 13
wind:
  dryden: {intensity: moderate}
  gusts:
    - {amplitude_mps: [3.5, 3.5, 3.0], length_m: [120, 120, 80], start_s: 100,
       frame: body, shape: ramp_hold}
