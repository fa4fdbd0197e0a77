# SPDX-License-Identifier: MIT
# MMAE, Rupp Fig. 21-22: aileron 1 fails hard at 4.5 s with the slower inputs 0.0873 sin 0.5t (the ambiguity case).
# deploy/scenarios/mmae-aileron-hard.yaml with inputs at 0.5 rad/s.
base: ../../../deploy/scenarios/mmae-aileron-hard.yaml
name: mmae-aileron-hard-slow
test_inputs:
  - {surface: aileron, amplitude_deg: 5.0, frequency_radps: 0.5}
  - {surface: aileron2, amplitude_deg: 5.0, frequency_radps: 0.5}
  - {surface: rudder, amplitude_deg: -5.0, frequency_radps: 0.5}
