# SPDX-License-Identifier: MIT
base: syntax-error.yaml
name: on-syntax-error
