# SPDX-License-Identifier: MIT
# The base of the MRAC campaigns (deploy/campaigns/tuning-mrac.yaml, envelope-mrac.yaml):
# mrac-jam-mrac.yaml (Rupp's aircraft, elevators of efficiencies 1.0 / 0.9 / 1.1, the MRAC
# holding the trim pitch, Lambda = s+10, Gamma = 0.2) with the default (robust) preset, Rupp's
# +50 % initial parameter error and no sensor noise, as in the thesis's figures (the
# tracking criterion of docs/schemes/mrac.md is theirs); the campaigns draw the failures,
# the flight point and the turbulence.
base: mrac-jam-mrac.yaml
name: mrac-hold
components:
  sensors: {noise: false}
  mrac: {preset: robust, initial_error: 0.5}
