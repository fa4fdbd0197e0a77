# SPDX-License-Identifier: MIT
# SFDI robust weights (issue 21), one point of the tuning grid: fault-free, 36 m/s at 50 m,
# turbulence moderate, the observer's model error -0.05, 900 s. `fdisim sfdi-tune` over the eight
# files of this folder (seeds 2900, 2901: tuning seeds) writes ../weights-robust-pass1.txt (pass 1; pass2/ then
# writes ../weights-robust.txt), with weights L = 1 (none given).
base: ../../scenarios/sfdi-fault-free.yaml
name: sfdi-tune-robust-36-moderate
duration_s: 900
initial:
  trim: {airspeed_mps: 36.0, altitude_m: 50.0, heading_deg: 0.0}
wind:
  dryden: {intensity: moderate}
  gusts:
    - {amplitude_mps: [3.5, 3.5, 3.0], length_m: [120, 120, 80], start_s: 300, frame: body, shape: ramp_hold}
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: robust, model_uncertainty: -0.05}}
