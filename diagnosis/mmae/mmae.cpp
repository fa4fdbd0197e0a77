// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/mmae.h"

#include <algorithm>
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
  msg << "Mmae: " << field << ": expected " << expected << ", found " << found;
  throw std::invalid_argument(msg.str());
}

const Mmae::Params& checked(const Mmae::Params& p) {
  require(p.ts_s > 0.0, "ts_s", "> 0", p.ts_s);
  require(p.sigma0 > 0.0, "sigma0", "> 0", p.sigma0);
  require(p.rv >= 0.0, "rv", ">= 0", p.rv);
  require(p.rr > 0.0, "rr", "> 0", p.rr);
  require(p.rr_diag.size() == 0 || p.rr_diag.size() == p.model.outputs(), "rr_diag",
          "empty or one entry per output", static_cast<double>(p.rr_diag.size()));
  require(p.rr_diag.size() == 0 || p.rr_diag.minCoeff() > 0.0, "rr_diag", "entries > 0",
          p.rr_diag.size() ? p.rr_diag.minCoeff() : 0.0);
  require(p.p_floor >= 0.0 && p.p_floor < 0.1, "p_floor", "in [0, 0.1)", p.p_floor);
  require(p.p_initial_failure >= p.p_floor, "p_initial_failure", ">= p_floor", p.p_initial_failure);
  require(p.evidence_margin_per_s >= 0.0, "evidence_margin_per_s", ">= 0", p.evidence_margin_per_s);
  require(!p.monitored_actuators.empty() || !p.monitored_sensors.empty(),
          "monitored_actuators/monitored_sensors", "at least one monitored component", 0);
  validate(p.declaration);
  return p;
}

}  // namespace

Mmae::Mmae(Params params)
    : params_(checked(params)),
      model_(params_.model, params_.normalization, "Mmae"),
      declaration_(params_.declaration, 0) {
  ScaledModel::check_indices(params_.monitored_actuators, model_.physical().inputs(), "Mmae",
                             "monitored_actuators");
  ScaledModel::check_indices(params_.monitored_sensors, model_.physical().outputs(), "Mmae",
                             "monitored_sensors");
  hypotheses_ = hypothesis_list(params_.monitored_actuators, params_.monitored_sensors,
                                params_.dual_failures);
  names_ = hypothesis_names(params_);
  const int singles =
      static_cast<int>(params_.monitored_actuators.size() + params_.monitored_sensors.size());
  require(params_.p_initial_failure * singles < 1.0, "p_initial_failure",
          "(number of hypotheses - 1) * p_initial_failure < 1", params_.p_initial_failure);
  filters_.resize(hypotheses_.size());
  for (int k = 0; k <= singles; ++k) {
    active_.push_back(k);
    filters_[static_cast<std::size_t>(k)].emplace(make_filter(k));
  }
  probabilities_.emplace(initial_p_on(active_, 0), params_.p_floor);
  last_.probabilities = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hypotheses_.size()));
  last_.x_hat = model_.physical().x_op;
}

KalmanFilter Mmae::make_filter(int k) const {
  const LinearModel failed =
      hard_failure_model(model_.normalized(), hypotheses_[static_cast<std::size_t>(k)]);
  KalmanFilter::Params kf;
  kf.model = numerics::euler_discretize(failed, params_.ts_s);  // Rupp Eq. 3.37
  kf.Gv = kf.model.Gamma;  // input noise enters with the inputs; a failed actuator passes none
  const int n = failed.states(), m = failed.inputs(), p = failed.outputs();
  kf.Rv = params_.rv * Eigen::MatrixXd::Identity(m, m);          // Rupp Eq. 3.38
  kf.Rr = measurement_noise(params_.rr, params_.rr_diag, p);     // Rupp Eq. 3.38
  kf.Sigma0 = params_.sigma0 * Eigen::MatrixXd::Identity(n, n);  // Rupp Eq. 3.38
  add_turbulence(params_.turbulence, kf.Gv, kf.Rv, kf.Rr);       // ours; none: Rupp's
  return KalmanFilter(std::move(kf));
}

Eigen::VectorXd Mmae::initial_p_on(const std::vector<int>& active, int favoured) const {
  const auto it = std::find(active.begin(), active.end(), favoured);
  return initial_probabilities(static_cast<int>(active.size()),
                               static_cast<int>(it - active.begin()), params_.p_initial_failure);
}

const KalmanFilter* Mmae::filter(int k) const {
  if (k < 0 || k >= static_cast<int>(filters_.size())) return nullptr;
  const auto& f = filters_[static_cast<std::size_t>(k)];
  return f ? &*f : nullptr;
}

Mmae::Output Mmae::step(const Input& in) {
  if (!model_.accepts(in.u, in.y)) {
    Output out = last_;
    out.valid = false;
    return out;
  }
  const Eigen::VectorXd u_n = model_.input_to_normalized(in.u);
  const Eigen::VectorXd y_n = model_.output_to_normalized(in.y);
  const Eigen::Index n_active = static_cast<Eigen::Index>(active_.size());
  Eigen::VectorXd log_density(n_active);
  for (Eigen::Index j = 0; j < n_active; ++j) {
    KalmanFilter& f = *filters_[static_cast<std::size_t>(active_[static_cast<std::size_t>(j)])];
    f.update(y_n, u_n);
    log_density(j) = f.log_density();
    // The evidence margin (ours, Params::evidence_margin_per_s) on every failure hypothesis.
    if (active_[static_cast<std::size_t>(j)] != 0) {
      log_density(j) -= params_.evidence_margin_per_s * params_.ts_s;
    }
  }
  const Eigen::VectorXd& p = probabilities_->update(log_density);  // Rupp Eq. 3.30-3.31

  Output out;
  out.valid = true;
  out.level = level_;
  out.probabilities = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hypotheses_.size()));
  Eigen::VectorXd x_n = Eigen::VectorXd::Zero(model_.physical().states());
  for (Eigen::Index j = 0; j < n_active; ++j) {
    const int k = active_[static_cast<std::size_t>(j)];
    out.probabilities(k) = p(j);
    x_n += p(j) * filters_[static_cast<std::size_t>(k)]->x_filtered();  // Rupp Eq. 3.1
  }
  out.x_hat = model_.state_to_physical(x_n);
  declaration_.step(out.probabilities);
  out.declared = declaration_.declared();
  out.fault_detected = declaration_.fault_detected();

  for (int k : active_) filters_[static_cast<std::size_t>(k)]->predict(u_n);

  if (params_.dual_failures) {
    if (level_ == 0 && out.declared > 0) {
      enter_level_1(out.declared);
    } else if (level_ == 1 && declaration_.no_failure_confirmed()) {
      back_out();
    }
  }
  last_ = out;
  return out;
}

void Mmae::enter_level_1(int single) {
  const Hypothesis& root = hypotheses_[static_cast<std::size_t>(single)];
  const KalmanFilter& from = *filters_[static_cast<std::size_t>(single)];
  std::vector<int> active{0};
  for (int k = 1; k < static_cast<int>(hypotheses_.size()); ++k) {
    const Hypothesis& h = hypotheses_[static_cast<std::size_t>(k)];
    if (k == single || (h.order() == 2 && h.contains(root))) active.push_back(k);
  }
  for (int k : active) {
    auto& f = filters_[static_cast<std::size_t>(k)];
    if (!f) {
      f.emplace(make_filter(k));
      f->set_prediction(from.x_predicted(), from.Sigma_predicted());
    }
  }
  for (int k : active_) {
    if (std::find(active.begin(), active.end(), k) == active.end()) {
      filters_[static_cast<std::size_t>(k)].reset();
    }
  }
  active_ = active;
  probabilities_->reset(initial_p_on(active_, single));
  declaration_.reset(single);
  level_ = 1;
  level_1_root_ = single;
}

void Mmae::back_out() {
  const KalmanFilter& nf = *filters_[0];
  const int singles =
      static_cast<int>(params_.monitored_actuators.size() + params_.monitored_sensors.size());
  std::vector<int> active;
  for (int k = 0; k <= singles; ++k) {
    active.push_back(k);
    auto& f = filters_[static_cast<std::size_t>(k)];
    if (!f) {
      f.emplace(make_filter(k));
      f->set_prediction(nf.x_predicted(), nf.Sigma_predicted());
    }
  }
  for (int k = singles + 1; k < static_cast<int>(filters_.size()); ++k) {
    filters_[static_cast<std::size_t>(k)].reset();
  }
  active_ = active;
  probabilities_->reset(initial_p_on(active_, 0));
  declaration_.reset(-1);
  level_ = 0;
  level_1_root_ = -1;
}

std::vector<std::string> Mmae::hypothesis_names(const Params& p) {
  std::vector<std::string> names;
  for (const Hypothesis& h :
       hypothesis_list(p.monitored_actuators, p.monitored_sensors, p.dual_failures)) {
    names.push_back(hypothesis_name(h, p.model));
  }
  return names;
}

std::vector<std::string> Mmae::signal_names(const Params& p) {
  std::vector<std::string> s;
  for (const std::string& n : hypothesis_names(p)) s.push_back("p:" + n);
  for (const std::string& n : p.model.state_names) s.push_back("xhat:" + n);
  s.insert(s.end(), {"declared", "fault_detected", "level"});
  return s;
}

Eigen::VectorXd Mmae::signals(const Output& out) const {
  const Eigen::Index h = static_cast<Eigen::Index>(names_.size());
  const Eigen::Index n = model_.physical().states();
  Eigen::VectorXd s(h + n + 3);
  s.head(h) = out.probabilities;
  s.segment(h, n) = out.x_hat;
  s(h + n) = out.declared;
  s(h + n + 1) = out.fault_detected ? 1.0 : 0.0;
  s(h + n + 2) = out.level;
  return s;
}

}  // namespace fdisim::diagnosis
