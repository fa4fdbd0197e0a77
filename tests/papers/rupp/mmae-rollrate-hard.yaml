# SPDX-License-Identifier: MIT
# MMAE, Rupp Fig. 25-26: roll-rate sensor 1 fails hard at 4.5 s: it outputs its white noise only (Sec. 3.4; sigma 0.02 rad/s = 1.146 deg/s, the thesis's variance 0.0004).
# deploy/scenarios/mmae-aileron-hard.yaml with this fault.
base: ../../../deploy/scenarios/mmae-aileron-hard.yaml
name: mmae-rollrate-hard
faults:
  - {sensor: p, kind: hard_failure, sigma: 1.1459, start_s: 4.5}
