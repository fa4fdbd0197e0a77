# SPDX-License-Identifier: MIT
name: loop-self
base: loop-self.yaml
