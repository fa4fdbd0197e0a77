// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/emmae.h"

#include <limits>
#include <sstream>
#include <stdexcept>

#include "diagnosis/mmae/measurement_noise.h"
#include "numerics/discretize.h"

namespace fdisim::diagnosis {

using numerics::KalmanFilter;
using numerics::LinearModel;

namespace {

void require(bool ok, const char* field, const std::string& expected, double found) {
  if (ok) return;
  std::ostringstream msg;
  msg << "Emmae: " << field << ": expected " << expected << ", found " << found;
  throw std::invalid_argument(msg.str());
}

const Emmae::Params& checked(const Emmae::Params& p) {
  require(p.ts_s > 0.0, "ts_s", "> 0", p.ts_s);
  require(p.sigma10 > 0.0, "sigma10", "> 0", p.sigma10);
  require(p.sigma30 > 0.0, "sigma30", "> 0", p.sigma30);
  require(p.rv >= 0.0, "rv", ">= 0", p.rv);
  require(p.rr > 0.0, "rr", "> 0", p.rr);
  require(p.rr_diag.size() == 0 || p.rr_diag.size() == p.model.outputs(), "rr_diag",
          "empty or one entry per output", static_cast<double>(p.rr_diag.size()));
  require(p.rr_diag.size() == 0 || p.rr_diag.minCoeff() > 0.0, "rr_diag", "entries > 0",
          p.rr_diag.size() ? p.rr_diag.minCoeff() : 0.0);
  require(p.p_floor >= 0.0 && p.p_floor < 0.1, "p_floor", "in [0, 0.1)", p.p_floor);
  require(p.p_initial_failure >= p.p_floor, "p_initial_failure", ">= p_floor", p.p_initial_failure);
  const double hypotheses = static_cast<double>(p.actuators.size() + p.sensors.size());
  require(hypotheses > 0, "actuators/sensors", "at least one monitored component", 0);
  require(p.p_initial_failure * hypotheses < 1.0, "p_initial_failure",
          "(number of hypotheses - 1) * p_initial_failure < 1", p.p_initial_failure);
  for (const auto& m : p.actuators) require(m.Qp >= 0.0, "actuators.Qp", ">= 0", m.Qp);
  for (const auto& m : p.sensors) require(m.Qp >= 0.0, "sensors.Qp", ">= 0", m.Qp);
  require(p.jump_window_steps >= 0, "jump_window_steps", ">= 0 (0 = off)", p.jump_window_steps);
  require(p.jump_tail > 0.0 && p.jump_tail < 1.0, "jump_tail", "in (0, 1)", p.jump_tail);
  require(p.jump_qp > 0.0, "jump_qp", "> 0", p.jump_qp);
  require(p.evidence_margin_per_s >= 0.0, "evidence_margin_per_s", ">= 0", p.evidence_margin_per_s);
  validate(p.declaration);
  return p;
}

std::vector<int> indices(const std::vector<Emmae::Monitored>& list) {
  std::vector<int> out;
  for (const auto& m : list) out.push_back(m.index);
  return out;
}

KalmanFilter make_nf(const Emmae::Params& p, const ScaledModel& model) {
  const LinearModel& m = model.normalized();
  KalmanFilter::Params kf;
  kf.model = numerics::euler_discretize(m, p.ts_s);  // Rupp Eq. 3.37
  kf.Gv = kf.model.Gamma;
  kf.Rv = p.rv * Eigen::MatrixXd::Identity(m.inputs(), m.inputs());
  kf.Rr = measurement_noise(p.rr, p.rr_diag, m.outputs());
  kf.Sigma0 = p.sigma10 * Eigen::MatrixXd::Identity(m.states(), m.states());
  add_turbulence(p.turbulence, kf.Gv, kf.Rv, kf.Rr);  // ours; none: Rupp's
  return KalmanFilter(std::move(kf));
}

FailureEkf make_ekf(const Emmae::Params& p, const ScaledModel& model, FailureParameterKind kind,
                    const Emmae::Monitored& monitored) {
  const LinearModel& m = model.normalized();
  FailureParameterModel fm(numerics::euler_discretize(m, p.ts_s), kind, monitored.index);
  FailureEkf::Params ekf;
  ekf.Rv = p.rv * Eigen::MatrixXd::Identity(fm.Gv().cols(), fm.Gv().cols());    // Eq. 4.61
  ekf.Rr = measurement_noise(p.rr, p.rr_diag, m.outputs());                     // Eq. 4.61
  ekf.Sigma10 = p.sigma10 * Eigen::MatrixXd::Identity(m.states(), m.states());  // Eq. 4.61
  ekf.Sigma30 = p.sigma30;                                                      // Eq. 4.61
  ekf.Qp = monitored.Qp;                                                        // Eq. 4.60
  ekf.jump_window_steps = p.jump_window_steps;
  ekf.jump_tail = p.jump_tail;
  ekf.jump_qp = p.jump_qp;
  ekf.Qx = p.turbulence.process;  // ours; empty: Rupp's EKF
  if (p.turbulence.measurement.size() != 0) ekf.Rr += p.turbulence.measurement;
  // The parameter starts at the operating point (deviation 0): a surface at trim, a sensor
  // reading its trim value.
  return FailureEkf(std::move(fm), std::move(ekf));
}

}  // namespace

Emmae::Emmae(Params params)
    : params_(checked(params)),
      model_(params_.model, params_.normalization, "Emmae"),
      nf_(make_nf(params_, model_)),
      probabilities_(initial_probabilities(
                         static_cast<int>(1 + params_.actuators.size() + params_.sensors.size()), 0,
                         params_.p_initial_failure),
                     params_.p_floor),
      declaration_(params_.declaration, 0) {
  ScaledModel::check_indices(indices(params_.actuators), model_.physical().inputs(), "Emmae",
                             "actuators");
  ScaledModel::check_indices(indices(params_.sensors), model_.physical().outputs(), "Emmae",
                             "sensors");
  names_ = hypothesis_names(params_);
  for (const auto& a : params_.actuators) {
    ekfs_.push_back(make_ekf(params_, model_, FailureParameterKind::actuator_position, a));
  }
  for (const auto& s : params_.sensors) {
    ekfs_.push_back(make_ekf(params_, model_, FailureParameterKind::sensor_output, s));
  }
  const Eigen::Index h = static_cast<Eigen::Index>(names_.size());
  last_.probabilities = probabilities_.p();
  last_.x_hat = model_.physical().x_op;
  last_.parameter = Eigen::VectorXd::Constant(h, std::numeric_limits<double>::quiet_NaN());
  last_.nis = Eigen::VectorXd::Zero(h);
}

Emmae::Output Emmae::step(const Input& in) {
  if (!model_.accepts(in.u, in.y)) {
    Output out = last_;
    out.valid = false;
    return out;
  }
  const Eigen::VectorXd u_n = model_.input_to_normalized(in.u);
  const Eigen::VectorXd y_n = model_.output_to_normalized(in.y);
  const Eigen::Index h = static_cast<Eigen::Index>(names_.size());
  Eigen::VectorXd log_density(h);
  Eigen::VectorXd nis(h);
  nf_.update(y_n, u_n);
  log_density(0) = nf_.log_density();
  nis(0) = nf_.nis();
  for (Eigen::Index k = 1; k < h; ++k) {
    FailureEkf& ekf = ekfs_[static_cast<std::size_t>(k - 1)];
    ekf.update(y_n, u_n);
    // The evidence margin (ours, Params::evidence_margin_per_s); 0: Rupp Eq. 3.31.
    log_density(k) = ekf.log_density() - params_.evidence_margin_per_s * params_.ts_s;
    nis(k) = ekf.nis();
  }
  const Eigen::VectorXd& p = probabilities_.update(log_density);  // Rupp Eq. 3.30-3.31

  Output out;
  out.valid = true;
  out.probabilities = p;
  const Eigen::Index n = model_.physical().states();
  Eigen::VectorXd x_n = p(0) * nf_.x_filtered();  // Rupp Eq. 3.1
  out.parameter = Eigen::VectorXd::Constant(h, std::numeric_limits<double>::quiet_NaN());
  out.nis = nis;
  for (Eigen::Index k = 1; k < h; ++k) {
    const FailureEkf& ekf = ekfs_[static_cast<std::size_t>(k - 1)];
    x_n += p(k) * ekf.z_filtered().head(n);
    const int i = ekf.model().index();
    out.parameter(k) = ekf.model().kind() == FailureParameterKind::actuator_position
                           ? model_.input_to_physical(i, ekf.parameter())
                           : model_.output_to_physical(i, ekf.parameter());
  }
  out.x_hat = model_.state_to_physical(x_n);
  declaration_.step(p);
  out.declared = declaration_.declared();
  out.fault_detected = declaration_.fault_detected();

  nf_.predict(u_n);
  for (FailureEkf& ekf : ekfs_) ekf.predict(u_n);
  last_ = out;
  return out;
}

std::vector<std::string> Emmae::hypothesis_names(const Params& p) {
  std::vector<std::string> names = {"no_failure"};
  for (const auto& a : p.actuators) {
    names.push_back(p.model.input_names.at(static_cast<std::size_t>(a.index)));
  }
  for (const auto& s : p.sensors) {
    names.push_back(p.model.output_names.at(static_cast<std::size_t>(s.index)));
  }
  return names;
}

std::vector<std::string> Emmae::signal_names(const Params& p) {
  const std::vector<std::string> names = hypothesis_names(p);
  std::vector<std::string> s;
  for (const std::string& n : names) s.push_back("p:" + n);
  // No parameter for the no-failure hypothesis (it has none): failure hypotheses only.
  for (std::size_t k = 1; k < names.size(); ++k) s.push_back("param:" + names[k]);
  for (const std::string& n : p.model.state_names) s.push_back("xhat:" + n);
  s.insert(s.end(), {"declared", "fault_detected"});
  for (const std::string& n : names) s.push_back("nis:" + n);
  return s;
}

Eigen::VectorXd Emmae::signals(const Output& out) const {
  const Eigen::Index h = static_cast<Eigen::Index>(names_.size());
  const Eigen::Index n = model_.physical().states();
  Eigen::VectorXd s(2 * h - 1 + n + 2 + h);
  s.head(h) = out.probabilities;
  s.segment(h, h - 1) = out.parameter.tail(h - 1);
  s.segment(2 * h - 1, n) = out.x_hat;
  s(2 * h - 1 + n) = out.declared;
  s(2 * h + n) = out.fault_detected ? 1.0 : 0.0;
  s.segment(2 * h + n + 1, h) = out.nis;
  return s;
}

}  // namespace fdisim::diagnosis
