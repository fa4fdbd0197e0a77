// SPDX-License-Identifier: MIT
#include "numerics/linear_model.h"

#include <stdexcept>

#include "numerics/invalid_argument.h"

namespace fdisim::numerics {
namespace {

void check_names(const std::string& what, const char* field, const std::vector<std::string>& names,
                 int expected) {
  if (static_cast<int>(names.size()) != expected) {
    fail_expected(what, field, std::to_string(expected) + " names",
                  static_cast<long>(names.size()));
  }
}

Eigen::VectorXd or_zero(const Eigen::VectorXd& v, int n) {
  return v.size() == 0 ? Eigen::VectorXd::Zero(n) : v;
}

}  // namespace

LinearModel validated(const LinearModel& model, const std::string& what) {
  LinearModel m = model;
  const int n = static_cast<int>(m.A.rows());
  if (n == 0 || m.A.cols() != n) fail_expected(what, "A", "a non-empty square matrix", m.A.cols());
  if (m.B.rows() != n) fail_expected(what, "B", std::to_string(n) + " rows", m.B.rows());
  if (m.B.cols() == 0) fail_expected(what, "B", "at least one column", 0);
  if (m.C.cols() != n) fail_expected(what, "C", std::to_string(n) + " columns", m.C.cols());
  if (m.C.rows() == 0) fail_expected(what, "C", "at least one row", 0);
  const int inputs = m.inputs();
  const int outputs = m.outputs();
  if (m.D.size() == 0) m.D = Eigen::MatrixXd::Zero(outputs, inputs);
  if (m.D.rows() != outputs || m.D.cols() != inputs) {
    fail_expected(what, "D", std::to_string(outputs) + "x" + std::to_string(inputs), m.D.size());
  }
  check_names(what, "state_names", m.state_names, n);
  check_names(what, "input_names", m.input_names, inputs);
  check_names(what, "output_names", m.output_names, outputs);
  m.x_op = or_zero(m.x_op, n);
  m.u_op = or_zero(m.u_op, inputs);
  m.y_op = or_zero(m.y_op, outputs);
  if (m.x_op.size() != n)
    fail_expected(what, "x_op", std::to_string(n) + " entries", m.x_op.size());
  if (m.u_op.size() != inputs) {
    fail_expected(what, "u_op", std::to_string(inputs) + " entries", m.u_op.size());
  }
  if (m.y_op.size() != outputs) {
    fail_expected(what, "y_op", std::to_string(outputs) + " entries", m.y_op.size());
  }
  if (!m.A.allFinite() || !m.B.allFinite() || !m.C.allFinite() || !m.D.allFinite()) {
    fail_expected(what, "A/B/C/D", "finite entries", 0);
  }
  return m;
}

}  // namespace fdisim::numerics
