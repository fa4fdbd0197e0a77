// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/linear_model.h"

#include <sstream>
#include <stdexcept>

namespace fdisim::diagnosis {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& field,
                       const std::string& expected, long found) {
  std::ostringstream msg;
  msg << what << ": " << field << ": expected " << expected << ", found " << found;
  throw std::invalid_argument(msg.str());
}

void check_names(const std::string& what, const char* field, const std::vector<std::string>& names,
                 int expected) {
  if (static_cast<int>(names.size()) != expected) {
    fail(what, field, std::to_string(expected) + " names", static_cast<long>(names.size()));
  }
}

Eigen::VectorXd or_zero(const Eigen::VectorXd& v, int n) {
  return v.size() == 0 ? Eigen::VectorXd::Zero(n) : v;
}

}  // namespace

LinearModel validated(const LinearModel& model, const std::string& what) {
  LinearModel m = model;
  const int n = static_cast<int>(m.A.rows());
  if (n == 0 || m.A.cols() != n) fail(what, "A", "a non-empty square matrix", m.A.cols());
  if (m.B.rows() != n) fail(what, "B", std::to_string(n) + " rows", m.B.rows());
  if (m.B.cols() == 0) fail(what, "B", "at least one column", 0);
  if (m.C.cols() != n) fail(what, "C", std::to_string(n) + " columns", m.C.cols());
  if (m.C.rows() == 0) fail(what, "C", "at least one row", 0);
  const int inputs = m.inputs();
  const int outputs = m.outputs();
  if (m.D.size() == 0) m.D = Eigen::MatrixXd::Zero(outputs, inputs);
  if (m.D.rows() != outputs || m.D.cols() != inputs) {
    fail(what, "D", std::to_string(outputs) + "x" + std::to_string(inputs), m.D.size());
  }
  check_names(what, "state_names", m.state_names, n);
  check_names(what, "input_names", m.input_names, inputs);
  check_names(what, "output_names", m.output_names, outputs);
  m.x_op = or_zero(m.x_op, n);
  m.u_op = or_zero(m.u_op, inputs);
  m.y_op = or_zero(m.y_op, outputs);
  if (m.x_op.size() != n) fail(what, "x_op", std::to_string(n) + " entries", m.x_op.size());
  if (m.u_op.size() != inputs)
    fail(what, "u_op", std::to_string(inputs) + " entries", m.u_op.size());
  if (m.y_op.size() != outputs) {
    fail(what, "y_op", std::to_string(outputs) + " entries", m.y_op.size());
  }
  if (!m.A.allFinite() || !m.B.allFinite() || !m.C.allFinite() || !m.D.allFinite()) {
    fail(what, "A/B/C/D", "finite entries", 0);
  }
  return m;
}

LinearModel with_input_lag(const LinearModel& model, const std::vector<double>& tau_s) {
  const LinearModel m = validated(model, "with_input_lag");
  if (static_cast<int>(tau_s.size()) != m.inputs()) {
    fail("with_input_lag", "tau_s", std::to_string(m.inputs()) + " entries",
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
  return validated(out, "with_input_lag");
}

LinearModel with_failed_actuator(const LinearModel& model, int input) {
  if (input < 0 || input >= model.inputs()) {
    fail("with_failed_actuator", "input", "an index below " + std::to_string(model.inputs()),
         input);
  }
  LinearModel m = model;
  m.B.col(input).setZero();
  if (m.D.size() != 0) m.D.col(input).setZero();
  return m;
}

LinearModel with_failed_sensor(const LinearModel& model, int output) {
  if (output < 0 || output >= model.outputs()) {
    fail("with_failed_sensor", "output", "an index below " + std::to_string(model.outputs()),
         output);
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
    if (v.size() != size) fail("Normalization", field, std::to_string(size) + " entries", v.size());
    if ((v.array() <= 0.0).any() || !v.allFinite()) {
      fail("Normalization", field, "positive finite entries", 0);
    }
  };
  fill(s.x_scale, model.states(), "x_scale");
  fill(s.u_scale, model.inputs(), "u_scale");
  fill(s.y_scale, model.outputs(), "y_scale");
  return s;
}

LinearModel normalized(const LinearModel& model, const Normalization& scaling) {
  const LinearModel m = validated(model, "normalized");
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

DiscreteModel euler_discretize(const LinearModel& model, double ts_s) {
  if (!(ts_s > 0.0)) {
    std::ostringstream msg;
    msg << "euler_discretize: ts_s: expected > 0, found " << ts_s;
    throw std::invalid_argument(msg.str());
  }
  const LinearModel m = validated(model, "euler_discretize");
  DiscreteModel d;
  // Rupp Eq. 3.37
  d.F = ts_s * m.A + Eigen::MatrixXd::Identity(m.states(), m.states());
  d.G = ts_s * m.B;
  d.H = m.C;
  d.D = m.D;
  return d;
}

}  // namespace fdisim::diagnosis
