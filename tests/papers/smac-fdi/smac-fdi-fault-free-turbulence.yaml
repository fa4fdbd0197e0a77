# SPDX-License-Identifier: MIT
# SMAC-FDI (Ducard 2015) fault-free for 600 s in the turbulence of smac-fdi-wind.yaml
# (Dryden, W20 = 18.1 m/s: sigma_u = sigma_v = 2.5 m/s at 100 m, 3-sigma = 25 % of the
# 30 m/s cruise speed): the diagnoser must not raise an alarm. Two detectors side by side; the
# lock-in health evaluation, which must excite to be tested, has its own file
# (smac-fdi-fault-free-turbulence-lockin.yaml: only the active diagnoser's excitation reaches
# the plant, and a shadow lock-in reads every unexcited surface as stuck).
base: smac-fdi-wind.yaml
name: smac-fdi-fault-free-turbulence
duration_s: 600
faults: []
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    # Remark 1: adaptive Gamma2 threshold (experimental: docs/schemes/smac-fdi.md); with the
    # fixed one this flight has ~300 false alarms.
    params: {preset: loop, torque_factor: 0.75, arm_s: 10,
             experimental: {adaptive_threshold_gain: 3.0, adaptive_threshold_hz: 0.05}}
  - name: smac_norm
    kind: smac_fdi
    rate_hz: 50
    # The normalised detector of smac-fdi-wind-normalized.yaml, side by side (README, SMAC-FDI).
    params: {preset: loop, torque_factor: 0.75, normalized: true, norm_threshold: 6.5, arm_s: 10}
