# SPDX-License-Identifier: MIT
name: missing-base
base: no-such-file.yaml
