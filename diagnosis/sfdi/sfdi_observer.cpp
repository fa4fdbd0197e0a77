// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/sfdi_observer.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "diagnosis/sfdi/model_uncertainty.h"
#include "diagnosis/sfdi/turbulence_noise.h"

namespace fdisim::diagnosis::sfdi {
namespace {

constexpr double kMaxAttitude_rad = 1.2;  // about 69 deg

[[noreturn]] void fail(const std::string& field, const std::string& expected) {
  throw std::invalid_argument("sfdi." + field + " must be " + expected);
}

SfdiObserver::Params validated(SfdiObserver::Params p) {
  p.aircraft.validate();
  if (!(p.dt_s > 0.0) || !std::isfinite(p.dt_s)) fail("dt_s", "> 0 and finite");
  if (p.substeps < 1) fail("substeps", ">= 1");
  if (p.warmup_steps < 0) fail("warmup_steps", ">= 0");
  if (p.heading_aiding && !p.attitude_aiding) fail("heading_aiding", "used with attitude_aiding");
  const Eigen::Index rows =
      (p.attitude_aiding ? kOutputs + 2 : kOutputs) + (p.heading_aiding ? 1 : 0);
  if (p.gain.measurement_std.size() != 0 && p.gain.measurement_std.size() != rows) {
    fail("gain.measurement_std",
         "one entry per output (9, 11 with attitude_aiding, 12 with heading_aiding)");
  }
  if (!(p.model_uncertainty > -1.0 && p.model_uncertainty < 1.0)) {
    fail("model_uncertainty", "in (-1, 1)");
  }
  if (p.gain.process_std.size() == 0 && p.gain.integrator_std.size() == 0 &&
      p.gain.measurement_std.size() == 0) {
    p.gain = default_gain_design(p.dt_s, 1, p.attitude_aiding, p.heading_aiding);
  }
  return p;
}

ObserverModel make_model(const SfdiObserver::Params& p) {
  model::AircraftParams diag = with_derivative_error(p.aircraft, p.model_uncertainty);
  const model::AircraftModel m(diag);
  const model::TrimPoint trim = model::trim_straight_and_level(m, p.trim);
  return ObserverModel(std::move(diag), trim);
}

GainDesign design_of(const SfdiObserver::Params& p, const ObserverModel& model) {
  GainDesign g = p.gain;
  if (p.design_turbulence.enabled) {
    const TurbulenceNoise t = turbulence_noise(model, p.design_turbulence);
    const Eigen::MatrixXd Q = t.E * t.intensity.asDiagonal() * t.E.transpose();
    const Eigen::Index n = kObserverStates + (p.heading_aiding ? 1 : 0);
    g.process_density_extra = Eigen::MatrixXd::Zero(n, n);
    g.process_density_extra.topLeftCorner(Q.rows(), Q.cols()) = Q;  // psi: none (kinematic)
  }
  return g;
}

DecisionLogic::Params decision_params(const SfdiObserver::Params& p) {
  DecisionLogic::Params d;
  d.weights = p.weights;
  d.threshold = p.threshold;
  d.consecutive = p.consecutive;
  d.latch = p.latch;
  d.release_samples = p.release_samples;
  d.isolate_largest_exceeding = p.isolate_largest_exceeding;
  return d;
}

}  // namespace

model::DrydenParams SfdiObserver::light_turbulence() {
  model::DrydenParams d;
  d.enabled = true;
  d.wind_speed_20ft_mps = 7.7;
  return d;
}

double wrapped(double a_rad) { return std::remainder(a_rad, 2.0 * M_PI); }

GainDesign default_gain_design(double dt_s, int samples_averaged, bool attitude_aiding,
                               bool heading_aiding) {
  if (samples_averaged < 1) fail("samples_averaged", ">= 1");
  if (heading_aiding && !attitude_aiding) fail("heading_aiding", "used with attitude_aiding");
  const model::SensorNoise noise;
  GainDesign g;
  g.measurement_std.resize((attitude_aiding ? kOutputs + 2 : kOutputs) + (heading_aiding ? 1 : 0));
  g.measurement_std.head<kOutputs>() << noise.airspeed_mps, noise.alpha_rad, noise.beta_rad,
      noise.gyro_radps, noise.gyro_radps, noise.gyro_radps, noise.accel_mps2, noise.accel_mps2,
      noise.accel_mps2;
  if (attitude_aiding) g.measurement_std.segment<2>(kOutputs).setConstant(noise.attitude_rad);
  if (heading_aiding) g.measurement_std[kOutputs + 2] = noise.attitude_rad;
  g.measurement_std /= std::sqrt(static_cast<double>(samples_averaged));
  // Process noise for model error and unmodelled dynamics, small: the model (driven by the
  // measured deflections) rather than the states should explain the outputs, so that a
  // sensor fault charges its own integrator. The turbulence is added by the observer from
  // its design turbulence (SfdiObserver::Params::design_turbulence, turbulence_noise.h).
  g.process_std.resize(kObserverStates + (heading_aiding ? 1 : 0));
  g.process_std.head<kObserverStates>() << 0.3, 0.3, 0.3, 0.015, 0.015, 0.015, 0.001, 0.001;
  if (heading_aiding) g.process_std[kObserverStates] = 0.001;
  Eigen::VectorXd T_s(kOutputs);  // bias time constants [s]
  T_s << 0.5, 1.0, 2.0, 1.0, 0.5, 1.0, 0.3, 0.1, 0.2;
  g.integrator_std =
      g.measurement_std.head<kOutputs>().cwiseProduct((std::sqrt(dt_s) * T_s.cwiseInverse()));
  return g;
}

OutputVector measured_outputs(const model::SensorReadings& r) {
  OutputVector y;
  y << r.airspeed_mps, r.alpha_rad, r.beta_rad, r.gyro_B_radps, r.accel_B_mps2;
  return y;
}

std::vector<std::string> SfdiObserver::channel_names() {
  std::vector<std::string> names;
  for (model::OutputChannel c : model::sfdi_outputs()) names.push_back(model::name_of(c));
  return names;
}

SfdiObserver::SfdiObserver(Params params)
    : params_(validated(std::move(params))),
      model_(make_model(params_)),
      design_(design_of(params_, model_)),
      gain_(design_observer_gain(model_.linearize(params_.attitude_aiding, params_.heading_aiding),
                                 params_.dt_s, design_, params_.variant)),
      average_(params_.moving_average_window, "sfdi.moving_average_window"),
      decision_(decision_params(params_)),
      x_hat_(model_.trim_state()),
      psi_hat_(model_.trim_heading_rad()) {
  if (params_.baseline_tau_steps > 0.0) {
    ResidualBaseline::Params b;
    b.tau_steps = params_.baseline_tau_steps;
    b.start_steps = params_.baseline_start_steps;
    b.max_weighted = params_.baseline_max_weighted;
    b.L = params_.weights.L;
    baseline_.emplace(b);
  }
  if (!(gain_.closed_loop_radius < 1.0)) {
    std::ostringstream msg;
    msg << "sfdi.gain: the designed observer is not stable (spectral radius "
        << gain_.closed_loop_radius << ")";
    throw std::invalid_argument(msg.str());
  }
}

const SfdiObserver::Output& SfdiObserver::step(const Input& in) {
  const int n_surfaces = static_cast<int>(params_.aircraft.surfaces.size());
  ++out_.steps;
  out_.valid = !out_.diverged && in.y_m.allFinite() && in.attitude_rad.allFinite() &&
               in.deflection_rad.size() == n_surfaces && in.deflection_rad.allFinite() &&
               std::isfinite(in.throttle) && std::isfinite(in.heading_rad);
  if (!out_.valid) return out_;  // hold everything; the step is reported as invalid

  model::ControlState u;
  u.deflection_rad = in.deflection_rad;
  u.throttle = in.throttle;
  const ObserverState x_prior = model_.propagate(x_hat_, u, params_.dt_s, params_.substeps);
  out_.y_hat = model_.output(x_prior, u);  // SFDI Eq. (9c)
  const bool kfi = params_.variant == ObserverVariant::kfi;
  // Innovation: y_m - (y_hat + y_I), minus the bracket of SFDI Eq. (9e) / (8c).
  const OutputVector e =
      kfi ? OutputVector(in.y_m - out_.y_hat - x_I_) : OutputVector(in.y_m - out_.y_hat);
  const bool aided = params_.attitude_aiding, heading = params_.heading_aiding;
  // psi by the trapezoidal rule over the step (it does not enter f or h without wind).
  const double psi_prior = wrapped(
      psi_hat_ + 0.5 * params_.dt_s * (model_.heading_rate(x_hat_) + model_.heading_rate(x_prior)));
  Eigen::VectorXd innovation((aided ? kOutputs + 2 : kOutputs) + (heading ? 1 : 0));
  innovation.head<kOutputs>() = e;
  if (aided) innovation.segment<2>(kOutputs) = in.attitude_rad - x_prior.tail<2>();  // roll, pitch
  if (heading) innovation[kOutputs + 2] = wrapped(in.heading_rad - psi_prior);
  const Eigen::VectorXd dz = gain_.K * innovation;
  const ObserverState x_next = x_prior + dz.head<kObserverStates>();  // SFDI Eq. (9a) / (8a)
  const double psi_next = heading ? wrapped(psi_prior + dz[kObserverStates]) : psi_prior;
  // Past +-kMaxAttitude_rad in roll or pitch the linear gain no longer describes the model
  // (and Eq. 2c nears its singularity): the estimate has diverged. Report it and hold.
  if (!(x_next.allFinite() && dz.allFinite() && std::abs(x_next[6]) < kMaxAttitude_rad &&
        std::abs(x_next[7]) < kMaxAttitude_rad)) {
    out_.diverged = true;
    out_.valid = false;
    return out_;
  }
  x_hat_ = x_next;
  psi_hat_ = psi_next;
  if (kfi) {
    x_I_ += dz.tail<kOutputs>();  // SFDI Eq. (9b)
    out_.residual = x_I_;         // SFDI Eq. (9d): y_I is the residual
  } else {
    out_.residual = -e;  // SFDI Sec. 3: e = y_hat - y_m
  }

  out_.filtered = average_.step(out_.residual);  // SFDI Sec. 5.1
  // Ours (issue 21): less the fault-free offset, learnt during the warm-up too, held in alarm.
  if (baseline_) out_.filtered = baseline_->step(out_.filtered, out_.fault_detected);
  if (out_.steps <= params_.warmup_steps) return out_;
  const DecisionLogic::Output& d = decision_.step(out_.filtered);
  out_.weighted = d.weighted;
  out_.fault_detected = d.fault_detected;
  out_.isolated = d.isolated;
  return out_;
}

std::vector<std::string> SfdiObserver::signal_names() const {
  std::vector<std::string> names;
  const std::vector<std::string> ch = channel_names();
  for (const char* group : {"y_hat", "residual", "filtered", "weighted"}) {
    for (const std::string& c : ch) names.push_back(std::string(group) + "." + c);
  }
  names.push_back("fault_detected");
  names.push_back("isolated");
  names.push_back("valid");
  names.push_back("diverged");
  return names;
}

std::vector<double> SfdiObserver::values() const {
  std::vector<double> v;
  for (const OutputVector* x : {&out_.y_hat, &out_.residual, &out_.filtered, &out_.weighted}) {
    for (int i = 0; i < kOutputs; ++i) v.push_back((*x)[i]);
  }
  v.push_back(out_.fault_detected ? 1.0 : 0.0);
  v.push_back(static_cast<double>(out_.isolated));
  v.push_back(out_.valid ? 1.0 : 0.0);
  v.push_back(out_.diverged ? 1.0 : 0.0);
  return v;
}

}  // namespace fdisim::diagnosis::sfdi
