# SPDX-License-Identifier: MIT
# flight.yaml's faults (elevator1 from 10 s, rudder from 20 s) in a flight too short for them.
base: flight.yaml
name: bad-value-inherited
duration_s: 15
