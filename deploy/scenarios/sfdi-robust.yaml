# SPDX-License-Identifier: MIT
# The SFDI observer as deployed by default (preset robust, issue 21): sfdi-fault-free.yaml's
# 1800 s fault-free flight in light turbulence, seed 42 (not a tuning seed), with the robust
# decision and its weights (deploy/sfdi/weights-robust.txt, `fdisim sfdi-tune` on
# deploy/sfdi/sfdi-tune-robust-*.yaml, tuning seeds only). The base of the envelope campaign
# deploy/campaigns/envelope-sfdi.yaml and of the tuning campaign tuning-sfdi.yaml.
base: sfdi-fault-free.yaml
name: sfdi-robust
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: robust, weights: ../sfdi/weights-robust.txt}}
