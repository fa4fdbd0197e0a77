# SPDX-License-Identifier: MIT
# smac-fdi-wind.yaml with the adaptive Gamma2 threshold of SMAC-FDI Remark 1 (Sec. 3.2.3):
# the paper's Sec. 4 faults in its turbulence.
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
base: smac-fdi-wind.yaml
name: smac-fdi-wind-adaptive
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    # Remark 1: adaptive Gamma2 threshold: 3 x a 0.05 Hz low-pass of the fault-free Gamma2,
    # never under 0.025 rad/s; 10 s to learn the flight condition. Experimental (tried, not
    # adopted: it detects 6 of 50 faults; docs/schemes/smac-fdi.md, "Experimental options").
    params: {preset: loop, torque_factor: 0.75, arm_s: 10,
             experimental: {adaptive_threshold_gain: 3.0, adaptive_threshold_hz: 0.05}}
