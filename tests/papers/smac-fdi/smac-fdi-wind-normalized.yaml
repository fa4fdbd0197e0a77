# SPDX-License-Identifier: MIT
# smac-fdi-wind.yaml with the normalised detector (not in the paper; README "SMAC-FDI"):
# the paper's Sec. 4 faults in its turbulence.
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
base: smac-fdi-wind.yaml
name: smac-fdi-wind-normalized
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    # Normalised detector (README, SMAC-FDI): each axis's LP1 residual in units of its own
    # running fault-free spread, so that the roll turbulence does not hide a pitch bias;
    # Gamma2 (about 2.4 without a fault) against 6.5; 10 s to learn the flight condition.
    params: {preset: loop, torque_factor: 0.75, normalized: true, norm_threshold: 6.5, arm_s: 10}
