# SPDX-License-Identifier: MIT
# SFDI robust weights (issue 21), one point of the tuning grid: fault-free, 30 m/s at 300 m,
# turbulence none, the observer's model error 0.05, 900 s. `fdisim sfdi-tune` over the eight
# files of this folder (seeds 2900, 2901: tuning seeds) writes ../weights-robust-pass1.txt (pass 1; pass2/ then
# writes ../weights-robust.txt), with weights L = 1 (none given).
base: ../../scenarios/sfdi-fault-free.yaml
name: sfdi-tune-robust-30-none
duration_s: 900
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 300.0, heading_deg: 0.0}
wind: {}
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: robust, model_uncertainty: 0.05}}
