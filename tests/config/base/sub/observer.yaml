# SPDX-License-Identifier: MIT
# A partial base in another folder: its relative paths are from this folder.
aircraft: ../../../../deploy/aircraft/smac-fdi.yaml
diagnosers:
  - {name: sfdi, kind: sfdi, params: {variant: kfi, weights: ../../../../deploy/sfdi/weights.txt}}
