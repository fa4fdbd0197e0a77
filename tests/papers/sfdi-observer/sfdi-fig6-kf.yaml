# SPDX-License-Identifier: MIT
# SFDI Fig. 6 (Sec. 4.1), KF variant: a 5 deg/s bias step on p at 10 s, no turbulence,
# noise on; the pair sfdi-fig6-kf / sfdi-fig6-kfi compares the coupling of the fault into the
# other residuals. The gain design of the Table 4 runs without their heading aiding (README "SFDI observer"). The observer's decision is not armed before 10 s (warm-up 5 s here).
# heading_aiding: false (the phase-3 design, roll/pitch aiding only): with the heading aided
# too (the kind's default; measured with T_V = 8 s) the coupling is KF 0.013, KFI 0.014, i.e. the KFI's
# advantage of Fig. 6 is not seen there (README "SFDI observer", KF vs KFI).
name: sfdi-fig6-kf
aircraft: ../../../deploy/aircraft/smac-fdi.yaml
duration_s: 30
base_rate_hz: 200
seed: 7
initial:
  trim: {airspeed_mps: 30.0, altitude_m: 100.0, heading_deg: 0.0}
components:
  plant: {}
  sensors: {noise: true}
  autopilot: {}
  recorder: {rate_divider: 4}
faults:
  - {sensor: p, kind: bias, value: 5.0, start_s: 10}
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: project, variant: kf, model_uncertainty: 0.05, warmup_s: 5, heading_aiding: false}}
