// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/model_variants.h"

#include <stdexcept>

#include "numerics/invalid_argument.h"

namespace fdisim::diagnosis {

using numerics::LinearModel;

LinearModel with_input_lag(const LinearModel& model, const std::vector<double>& tau_s) {
  const LinearModel m = numerics::validated(model, "with_input_lag");
  if (static_cast<int>(tau_s.size()) != m.inputs()) {
    numerics::fail_expected("with_input_lag", "tau_s", std::to_string(m.inputs()) + " entries",
                            static_cast<long>(tau_s.size()));
  }
  std::vector<int> lagged;
  for (int j = 0; j < m.inputs(); ++j) {
    if (tau_s[static_cast<std::size_t>(j)] > 0.0) lagged.push_back(j);
  }
  const int n = m.states(), k = static_cast<int>(lagged.size());
  LinearModel out = m;
  out.A = Eigen::MatrixXd::Zero(n + k, n + k);
  out.A.topLeftCorner(n, n) = m.A;
  out.B = Eigen::MatrixXd::Zero(n + k, m.inputs());
  out.B.topRows(n) = m.B;
  out.C = Eigen::MatrixXd::Zero(m.outputs(), n + k);
  out.C.leftCols(n) = m.C;
  out.x_op.resize(n + k);
  out.x_op.head(n) = m.x_op;
  for (int l = 0; l < k; ++l) {
    const int j = lagged[static_cast<std::size_t>(l)];
    const double tau = tau_s[static_cast<std::size_t>(j)];
    out.A.block(0, n + l, n, 1) = m.B.col(j);  // the lagged input acts on the dynamics
    out.A(n + l, n + l) = -1.0 / tau;
    out.B.col(j).setZero();
    out.B(n + l, j) = 1.0 / tau;
    out.C.col(n + l) = m.D.col(j);
    out.D.col(j).setZero();
    out.x_op(n + l) = m.u_op(j);
    out.state_names.push_back("lag:" + m.input_names[static_cast<std::size_t>(j)]);
  }
  return numerics::validated(out, "with_input_lag");
}

LinearModel with_failed_actuator(const LinearModel& model, int input) {
  if (input < 0 || input >= model.inputs()) {
    numerics::fail_expected("with_failed_actuator", "input",
                            "an index below " + std::to_string(model.inputs()), input);
  }
  LinearModel m = model;
  m.B.col(input).setZero();
  if (m.D.size() != 0) m.D.col(input).setZero();
  return m;
}

LinearModel with_failed_sensor(const LinearModel& model, int output) {
  if (output < 0 || output >= model.outputs()) {
    numerics::fail_expected("with_failed_sensor", "output",
                            "an index below " + std::to_string(model.outputs()), output);
  }
  LinearModel m = model;
  m.C.row(output).setZero();
  if (m.D.size() != 0) m.D.row(output).setZero();
  return m;
}

Normalization validated(const Normalization& scaling, const LinearModel& model) {
  Normalization s = scaling;
  const auto fill = [](Eigen::VectorXd& v, int size, const char* field) {
    if (v.size() == 0) v = Eigen::VectorXd::Ones(size);
    if (v.size() != size)
      numerics::fail_expected("Normalization", field, std::to_string(size) + " entries", v.size());
    if ((v.array() <= 0.0).any() || !v.allFinite()) {
      numerics::fail_expected("Normalization", field, "positive finite entries", 0);
    }
  };
  fill(s.x_scale, model.states(), "x_scale");
  fill(s.u_scale, model.inputs(), "u_scale");
  fill(s.y_scale, model.outputs(), "y_scale");
  return s;
}

LinearModel normalized(const LinearModel& model, const Normalization& scaling) {
  const LinearModel m = numerics::validated(model, "normalized");
  const Normalization s = validated(scaling, m);
  const Eigen::VectorXd inv_x = s.x_scale.cwiseInverse();
  const Eigen::VectorXd inv_y = s.y_scale.cwiseInverse();
  LinearModel out = m;
  out.A = inv_x.asDiagonal() * m.A * s.x_scale.asDiagonal();
  out.B = inv_x.asDiagonal() * m.B * s.u_scale.asDiagonal();
  out.C = inv_y.asDiagonal() * m.C * s.x_scale.asDiagonal();
  out.D = inv_y.asDiagonal() * m.D * s.u_scale.asDiagonal();
  out.x_op = m.x_op.cwiseQuotient(s.x_scale);
  out.u_op = m.u_op.cwiseQuotient(s.u_scale);
  out.y_op = m.y_op.cwiseQuotient(s.y_scale);
  return out;
}

}  // namespace fdisim::diagnosis
