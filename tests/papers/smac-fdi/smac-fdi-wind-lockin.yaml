# SPDX-License-Identifier: MIT
# smac-fdi-wind-normalized.yaml with the lock-in health evaluation (not in the paper; README
# "SMAC-FDI", diagnosis/smac_fdi/lock_in_health_evaluator.h): the paper's Sec. 4 faults in the
# turbulence of smac-fdi-wind.yaml, isolated without the AHE's Lambda.
# Test: tests/diagnosis/smac_fdi/test_smac_fdi_scenarios.cpp. README "SMAC-FDI".
base: smac-fdi-wind.yaml
name: smac-fdi-wind-lockin
diagnosers:
  - name: smac
    kind: smac_fdi
    rate_hz: 50
    # Detector: the normalised one of smac-fdi-wind-normalized.yaml.
    # Health: lock-in (health: lock_in; lockin_* keep the library defaults: blocks 5..20, z 2,
    # tests up to 10 s). Excitation 6 deg at 2.5 Hz, not the paper's 2 deg at 1 Hz: the lock-in
    # needs the surface's moment above the turbulence at the excitation frequency, not the
    # loop's reaction (smac_fdi_lockin_probe, 5 seeds x 14 cases x 8 forced tests: at 1 Hz /
    # 2 deg 7 of 560 verdicts wrong, 436 undecided; at 2.5 Hz / 6 deg none wrong, 44
    # undecided); the roll it causes is about the paper's (~1 deg of bank). abort_s 10: the
    # normalised alarm flickers in turbulence, and with 0.4 s the search stopped before a
    # lock-in test could end (seeds 1-5: 7 isolated right with 0.4 s, 21 with 10 s).
    # release_fraction 0.8: the alarm, once raised, holds until Gamma2 < 0.8 x 6.5 (hysteresis,
    # phase 5). Without it Gamma2 hovering at 6.5 during the rudder fault made the alarm
    # chatter and re-cross just after the fault's end: false alarms at seeds 6 and 8.
    # Phase 7 (diagnosis/smac_fdi/README.md): the normaliser learned the faults it missed. Its
    # spread was a plain average for its first 80 s, so aileron1's undetected 30 s took s_p
    # from 0.042 to 0.073 rad/s (seed 10) and hid aileron2 and the rudder after it:
    # norm_average_s 10 keeps the plain average to the arming time, then s_i moves only at the
    # forgetting rate, norm_learn_hz 0.001 (a 30 s fault moves s^2 17 % of the way to its own
    # level, 31 % at 0.002). air_filter_hz 0: the 0.5 Hz prefilter delayed the gusts' sideslip
    # that C_n,beta turns into yaw moment: yaw LP1 rms 0.010-0.013 -> 0.008-0.009 rad/s (seed 3),
    # so the rudder's -0.03 rad/s stands out (beta comes from the accelerometer, not the vane).
    params: {preset: loop, torque_factor: 0.75, normalized: true, norm_threshold: 6.5, arm_s: 10,
             health: lock_in, excitation_amplitude_deg: 6, excitation_frequency_hz: 2.5,
             abort_s: 10, release_fraction: 0.8, air_filter_hz: 0, norm_learn_hz: 0.001,
             norm_average_s: 10}
