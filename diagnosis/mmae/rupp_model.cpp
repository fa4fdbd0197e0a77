// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/rupp_model.h"

namespace fdisim::diagnosis {

using numerics::LinearModel;

namespace {

// Trim of Rupp Eq. 3.33-3.34. The extracted state vector is garbled; u0 and w0 are read off
// the kinematic terms of A.7 (u' = -w0 q, v' = w0 p - u0 r, w' = u0 q), q0 = 1 and q2 = 0
// because A has no gravity term in w' from q2. Lift 1/2 rho V^2 S dCz/da atan(w0/u0)
// = 273 N against m g = 275 N confirms it. Thrust 50 N is legible in Eq. 3.34.
constexpr double kU0_mps = 38.3988;
constexpr double kW0_mps = 1.08312;
constexpr double kThrust0_N = 50.0;

std::vector<std::string> input_names() {
  return {"aileron_1_rad", "aileron_2_rad", "elevator_rad",
          "rudder_1_rad",  "rudder_2_rad",  "thrust_N"};
}

std::vector<std::string> output_names() {
  return {"p_1_radps", "p_2_radps", "q_radps", "r_1_radps", "r_2_radps", "u_mps", "v_mps", "w_mps"};
}

}  // namespace

LinearModel rupp_a7_model() {
  LinearModel m;
  m.A.resize(10, 10);
  // Rupp Eq. A.7, dynamic matrix (rows p', q', r', q0'..q3', u', v', w').
  m.A << -88.0302, 0, 24.5158, 0, 0, 0, 0, 0, -2.47149, 0,        //
      0, -30.4133, 0, 0, 0, 0, 0, 0.0223235, 0, -0.791409,        //
      6.90975, 0, -32.3376, 0, 0, 0, 0, 0, 0.985719, 0,           //
      0, 0, 0, 0, 0, 0, 0, 0, 0, 0,                               //
      0.5, 0, 0, 0, 0, 0, 0, 0, 0, 0,                             //
      0, 0.5, 0, 0, 0, 0, 0, 0, 0, 0,                             //
      0, 0, 0.5, 0, 0, 0, 0, 0, 0, 0,                             //
      0, -1.08312, 0, 0, 0, -19.62, 0, -0.0933396, 0, 0.0117212,  //
      1.08312, 0, -38.3988, 0, 19.62, 0, 0, 0, -2.05497, 0,       //
      0, 38.3988, 0, 0, 0, 0, 0, -0.255015, 0, -9.07353;
  m.B = Eigen::MatrixXd::Zero(10, 6);
  // Rupp Eq. A.7, input matrix: aileron 2 and rudder 2 are aileron 1 and rudder 1 scaled by
  // the efficiency 0.6 (Eq. 5.16).
  m.B.row(0) << 88.0302, 52.8181, 0, -6.90975, -4.14585, 0;
  m.B.row(1) << 0, 0, 49.2696, 0, 0, 0;
  m.B.row(2) << -6.90975, -4.14585, 0, 30.9557, 18.5734, 0;
  m.B(7, 5) = 0.03571;  // 1 / m [1/kg]
  m.C = Eigen::MatrixXd::Zero(8, 10);
  const int c_state[8] = {0, 0, 1, 2, 2, 7, 8, 9};  // Rupp Eq. A.7, measurement matrix
  for (int i = 0; i < 8; ++i) m.C(i, c_state[i]) = 1.0;
  m.state_names = {"p_radps", "q_radps", "r_radps", "q0",    "q1",
                   "q2",      "q3",      "u_mps",   "v_mps", "w_mps"};
  m.input_names = input_names();
  m.output_names = output_names();
  m.x_op = Eigen::VectorXd::Zero(10);
  m.x_op(3) = 1.0;
  m.x_op(7) = kU0_mps;
  m.x_op(9) = kW0_mps;
  m.u_op = Eigen::VectorXd::Zero(6);
  m.u_op(5) = kThrust0_N;
  m.y_op = m.C * m.x_op;
  return numerics::validated(m, "rupp_a7_model");
}

LinearModel rupp_a8_model() {
  const LinearModel full = rupp_a7_model();
  const int keep[8] = {0, 1, 2, 4, 5, 7, 8, 9};  // drop q0 (3) and q3 (6), Rupp App. A.3
  LinearModel m;
  m.A.resize(8, 8);
  m.B.resize(8, full.inputs());
  m.C.resize(full.outputs(), 8);
  m.x_op.resize(8);
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) m.A(i, j) = full.A(keep[i], keep[j]);
    m.B.row(i) = full.B.row(keep[i]);
    m.C.col(i) = full.C.col(keep[i]);
    m.x_op(i) = full.x_op(keep[i]);
    m.state_names.push_back(full.state_names[static_cast<std::size_t>(keep[i])]);
  }
  m.input_names = full.input_names;
  m.output_names = full.output_names;
  m.u_op = full.u_op;
  m.y_op = m.C * m.x_op;
  return numerics::validated(m, "rupp_a8_model");
}

Normalization rupp_a9_normalization() {
  Normalization s;
  s.x_scale.resize(8);
  s.x_scale << 0.1, 0.1, 0.1, 0.02, 0.03, 5, 2, 1;  // Rupp Eq. A.9, T_x
  s.u_scale.resize(6);
  s.u_scale << 0.1, 0.1, 0.1, 0.1, 0.1, 1;  // Rupp Eq. A.9, T_u
  s.y_scale.resize(8);
  s.y_scale << 0.1, 0.1, 0.1, 0.1, 0.1, 5, 2, 1;  // Rupp Eq. A.9, T_y
  return s;
}

}  // namespace fdisim::diagnosis
