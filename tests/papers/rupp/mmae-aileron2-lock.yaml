# SPDX-License-Identifier: MIT
# MMAE, Rupp Fig. 27-28: aileron 2 locks in place at 4.5 s (inputs 0.2618 sin t). The thesis shows MMAE fails on it: its hypotheses are hard failures only.
# deploy/scenarios/mmae-aileron-hard.yaml with 15 deg inputs and this fault.
base: ../../../deploy/scenarios/mmae-aileron-hard.yaml
name: mmae-aileron2-lock
test_inputs:
  - {surface: aileron, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: aileron2, amplitude_deg: 15.0, frequency_radps: 1.0}
  - {surface: rudder, amplitude_deg: -15.0, frequency_radps: 1.0}
faults:
  - {surface: aileron2, kind: lock_in_place, start_s: 4.5}
