# SPDX-License-Identifier: MIT
# The 28 kg model aircraft of Rupp, "MRAC, MMAE, EMMAE" (ETH 2005), Appendix A.2 (parameters)
# and A.4 (force and moment equations, Eq. A.10-A.11). Units: SI, angles in radians.
#
# Forces are wind-axis ("wind tunnel coordinate system", Eq. 5.20-5.22): X = drag, Y = side
# force, Z = lift, so force_axes: wind with CX = drag, CY = side force, CZ = lift. Moments are
# body-axis with DIMENSIONAL rates (dC/dp in s/rad: the p, q, r terms, not p_hat), Eq. A.11.
#
# The text extraction of Appendix A.2 is damaged (Eq. A.6 lists dC_N/d"gamma" four times and
# shifts units between lines). Rebuilt from what survives, each value checked against the
# linearised matrices of Appendix A.3 (Eq. A.7) and Eq. 2.63, which were recomputed from these
# values at Rupp's set points (u = 38.3988 m/s, w = 1.08312 m/s; and 67.7 m/s for Eq. 2.63):
# - dC_L/dbeta = -0.1, dC_N/dbeta = 0.1 [1/rad]: reproduce A(1,9) = -2.47 and A(3,9) = 0.986.
# - dC_L/dp = -0.1, dC_L/dr = 0.02, dC_N/dr = -0.1 [s/rad], dC_N/dp = 0: reproduce A(1,1) =
#   -88.0, A(3,1) = 6.91, A(1,3) = 24.5, A(3,3) = -32.3 (with the inertia below).
# - dC_M/dalpha = -0.1 [1/rad], dC_M/dq = -0.1 [s/rad] (the line printed as a second
#   "dC_M/dalpha" with unit s/rad): reproduce A(2,2) = -30.4, A(2,10) = -0.791 and Eq. 2.63's
#   -94.5 and -1.396.
# - "dC_L/dzeta = 0.1" is the aileron's dC_L/dxi (B(1,1) = 88.0 needs it; the rudder column
#   B(.,4) = (-6.91, 0, 30.96) needs dC_L/dzeta = 0 and dC_N/dzeta = 0.1).
# - dC_M/deta = 0.162: reproduces B(2,3) = 49.27 and Eq. 2.63's 153.153.
# Values the report does not give (chosen, with the reasoning):
# - span_m: 0.9. Not in A.2; A.3's lateral rows come out only with b = 0.9 m (the same value
#   as the mean chord l_mu, perhaps Rupp's own stand-in). A real 28 kg aircraft with
#   S = 2.5 m^2 would span about 4 m; 0.9 is kept so that linearisations of this file match
#   Rupp's A.3 (the MMAE/EMMAE filters were designed on it). It also sets the Dryden rate
#   filters' b.
# - thrust: Rupp uses the thrust force f [N] directly (nominal 50 N, Eq. 3.34); here a
#   throttle-proportional thrust, max 250 N, 0.2 s lag. Trim needs about 58 N at 38.4 m/s
#   (the MMAE set point) and about 150 N at 67.7 m/s (the MRAC set point of Eq. 2.63).
# - actuators: +-25 deg, 200 deg/s, 0.03 s lag (not in the report; a typical servo).
# Not recoverable: none of the A.6 values is missing after the cross-check, but the
# extraction leaves no trace of a dC_Y/dp, dC_Y/dr or of surface force terms, so they are 0.
name: rupp
mass_kg: 28.0
inertia_kgm2:            # Eq. A.5, as printed (Ixz entries +0.5)
  - [2.24, 0.0, 0.5]
  - [0.0, 6.37, 0.0]
  - [0.5, 0.0, 6.37]
wing_area_m2: 2.5        # S, projected surface
span_m: 0.9              # b, not in the report (see above)
chord_m: 0.9             # l_mu, aerodynamic mean chord
air_density_kgpm3: 1.167
gravity_mps2: 9.81
force_axes: wind         # Eq. A.10 in the wind-tunnel frame: CX drag, CY side, CZ lift
coefficients:
  # Eq. A.10: X = qS (43.6 a^4 - 8.47 a^3 + 1.33 a^2 + 0.1887 a + 0.0206 + dCx/dbeta |beta|)
  CX: {constant: 0.0206, alpha: 0.1887, alpha2: 1.33, alpha3: -8.47, alpha4: 43.6, abs_beta: 0.1}
  CY: {beta: -1.0}                      # Y = qS dCy/dbeta beta
  CZ: {constant: 0.0, alpha: 4.5}       # Z = qS (Cz0 + dCz/dalpha alpha)
  # Eq. A.11, dimensional rates [s/rad]
  Cl: {beta: -0.1, p: -0.1, r: 0.02}
  Cm: {constant: 0.0, alpha: -0.1, q: -0.1}
  Cn: {beta: 0.1, r: -0.1}
thrust:
  max_thrust_N: 250.0
  time_constant_s: 0.2
actuator_defaults:
  min_deg: -25.0
  max_deg: 25.0
  rate_limit_degps: 200.0
  time_constant_s: 0.03
surfaces:                # Rupp's xi (aileron), eta (elevator), zeta (rudder); clones: scenario
  - name: aileron
    group: aileron
    dCl: 0.1             # dC_L/dxi
  - name: elevator
    group: elevator
    dCm: 0.162           # dC_M/deta
  - name: rudder
    group: rudder
    dCn: 0.1             # dC_N/dzeta
