# SPDX-License-Identifier: MIT
# SFDI robust weights, pass 2 (issue 21): ../tune-30-none.yaml with the pass-1 weights, so that the baseline's
# clamp (|L_i b_i| <= baseline_max) acts as deployed. `fdisim sfdi-tune` over this folder
# (seeds 2900, 2901) writes ../../weights-robust.txt.
base: ../tune-30-none.yaml
name: sfdi-tune-robust-pass2-30-none
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: robust, model_uncertainty: 0.05, weights: ../../weights-robust-pass1.txt}}
