# SPDX-License-Identifier: MIT
base: loop-b.yaml
name: loop-a
