# SPDX-License-Identifier: MIT
# SFDI threshold tuning (Sec. 5.1, Eq. 10): the fault-free 1800 s flight of
# deploy/scenarios/sfdi-fault-free.yaml (turbulence, noise, model uncertainty) without weights
# (L = 1). `fdisim sfdi-tune` runs it with seeds 1000, 1001, ... and writes weights.txt beside
# this file; sfdi-fault-free.yaml then checks them at a seed that is not a tuning seed.
base: ../scenarios/sfdi-fault-free.yaml
name: sfdi-tune
seed: 1000
diagnosers:
  - {name: sfdi, kind: sfdi, params: {preset: project, variant: kfi, model_uncertainty: 0.05}}
