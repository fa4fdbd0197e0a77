# SPDX-License-Identifier: MIT
base: typo.yaml
name: on-typo
components:
  sensors: {noise: true}
