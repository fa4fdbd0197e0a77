# SPDX-License-Identifier: MIT
# SFDI Fig. 6 (Sec. 4.1), KFI variant: sfdi-fig6-kf.yaml (a 5 deg/s bias step on p at 10 s, no
# turbulence, noise on, the same gain design) with the integrator-augmented observer; the pair
# compares the coupling of the fault into the other residuals (README "SFDI observer").
base: sfdi-fig6-kf.yaml
name: sfdi-fig6-kfi
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: project, variant: kfi, model_uncertainty: 0.05, warmup_s: 5, heading_aiding: false}}
