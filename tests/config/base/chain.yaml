# SPDX-License-Identifier: MIT
# A base of a base: variant.yaml (on flight.yaml), shorter.
base: variant.yaml
name: chain
duration_s: 30
