// SPDX-License-Identifier: MIT
#include "model/wind_model.h"
#include "numerics/units.h"

#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace fdisim::model {

namespace {

using fdisim::numerics::kPi;
constexpr double kFtToM = 0.3048;
// MIL-F-8785C low-altitude model range; outside it the formulas are not defined.
constexpr double kMinAltitudeFt = 10.0;
constexpr double kMaxAltitudeFt = 1000.0;

[[noreturn]] void fail(const std::string& field, const std::string& expected, double got) {
  std::ostringstream os;
  os.precision(17);
  os << "WindParams." << field << " must be " << expected << " (got " << got << ")";
  throw std::invalid_argument(os.str());
}

void require_finite(const std::string& field, double v) {
  if (!std::isfinite(v)) fail(field, "finite", v);
}

void require_positive(const std::string& field, double v) {
  if (!(std::isfinite(v) && v > 0.0)) fail(field, "finite and > 0", v);
}

void require_non_negative(const std::string& field, double v) {
  if (!(std::isfinite(v) && v >= 0.0)) fail(field, "finite and >= 0", v);
}

template <class Check>
void each_axis(const std::string& field, const Eigen::Vector3d& v, Check check) {
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) check(field + "." + kAxis[i], v[i]);
}

void validate(const WindParams& p) {
  if (p.dt_ns <= 0) fail("dt_ns", "> 0", static_cast<double>(p.dt_ns));
  each_axis("constant_N_mps", p.constant_N_mps, require_finite);
  const DrydenParams& d = p.dryden;
  require_non_negative("dryden.wind_speed_20ft_mps", d.wind_speed_20ft_mps);
  require_positive("dryden.wingspan_m", d.wingspan_m);
  each_axis("dryden.sigma_mps", d.sigma_mps, require_non_negative);
  each_axis("dryden.scale_length_m", d.scale_length_m, require_positive);
  for (std::size_t i = 0; i < p.gusts.size(); ++i) {
    const std::string g = "gusts[" + std::to_string(i) + "]";
    each_axis(g + ".amplitude_mps", p.gusts[i].amplitude_mps, require_finite);
    each_axis(g + ".length_m", p.gusts[i].length_m, require_positive);
    const double start = p.gusts[i].start_s;
    // The bound keeps llround(start_s * 1e9) inside int64.
    if (!(std::isfinite(start) && start >= 0.0 && start <= 1e9))
      fail(g + ".start_s", "in [0, 1e9]", start);
  }
}

WindParams validated(WindParams p) {
  validate(p);
  return p;
}

}  // namespace

WindModel::WindModel(WindParams params)
    : params_(validated(std::move(params))),
      dt_s_(static_cast<double>(params_.dt_ns) * 1e-9),
      random_(params_.seed),
      gust_states_(params_.gusts.size()) {
  for (std::size_t i = 0; i < params_.gusts.size(); ++i) {
    // Scenario time to steps, as everywhere in fdisim: integer ns, then ceil(t_ns / dt_ns).
    const std::int64_t t_ns = std::llround(params_.gusts[i].start_s * 1e9);
    gust_states_[i].start_step = (t_ns + params_.dt_ns - 1) / params_.dt_ns;
  }
}

DrydenIntensity WindModel::intensity(double altitude_m) const {
  const DrydenParams& d = params_.dryden;
  DrydenIntensity out;
  if (d.explicit_intensity) {
    out.sigma_mps = d.sigma_mps;
    out.scale_length_m = d.scale_length_m;
  } else {
    double h_ft = altitude_m / kFtToM;
    if (!(h_ft >= kMinAltitudeFt)) h_ft = kMinAltitudeFt;  // also catches NaN
    if (h_ft > kMaxAltitudeFt) h_ft = kMaxAltitudeFt;
    // MIL-F-8785C 3.7.2.3, low altitude: sigma_w = 0.1 W20,
    // sigma_u / sigma_w = sigma_v / sigma_w = 1 / (0.177 + 0.000823 h)^0.4,
    // L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (h, L in ft).
    const double r04 = std::pow(0.177 + 0.000823 * h_ft, 0.4);
    const double sigma_w = 0.1 * d.wind_speed_20ft_mps;
    const double l_uv_m = h_ft / (r04 * r04 * r04) * kFtToM;
    out.sigma_mps = Eigen::Vector3d(sigma_w / r04, sigma_w / r04, sigma_w);
    out.scale_length_m = Eigen::Vector3d(l_uv_m, l_uv_m, h_ft * kFtToM);
  }
  // sigma_p^2 = int_0^inf Phi_p dw with MIL-F-8785C
  // Phi_p = sigma_w^2 / (V L_w) 0.8 (pi L_w / 4b)^(1/3) / (1 + (4 b w / (pi V))^2):
  // sigma_p^2 = 0.1 pi^2 sigma_w^2 (pi L_w / 4b)^(1/3) / (b L_w), independent of V.
  const double b = d.wingspan_m;
  const double l_w = out.scale_length_m.z();
  out.sigma_p_radps =
      out.sigma_mps.z() * kPi * std::sqrt(0.1 * std::cbrt(kPi * l_w / (4.0 * b)) / (b * l_w));
  return out;
}

void WindModel::step_turbulence(double altitude_m, double airspeed_mps, bool first) {
  const DrydenIntensity in = intensity(altitude_m);
  const double b = params_.dryden.wingspan_m;
  const double dx_m = airspeed_mps * dt_s_;  // distance flown over the step, frozen field
  const double l_u = in.scale_length_m.x(), l_v = in.scale_length_m.y(),
               l_w = in.scale_length_m.z();

  // Fixed draw order: one statement per draw, so evaluation order is the source's.
  const double n_u = random_.normal();
  const double n_v1 = random_.normal();
  const double n_v2 = random_.normal();
  const double n_w1 = random_.normal();
  const double n_w2 = random_.normal();
  const double n_p = random_.normal();

  double y_u, y_v, y_w, y_p;
  if (first) {
    filter_u_.reset(n_u);
    filter_v_.reset(n_v1, n_v2);
    filter_w_.reset(n_w1, n_w2);
    filter_p_.reset(n_p);
    y_u = filter_u_.output();
    y_v = filter_v_.output();
    y_w = filter_w_.output();
    y_p = filter_p_.output();
    derivative_q_.reset(y_w);
    derivative_r_.reset(y_v);
  } else {
    y_u = filter_u_.step(dx_m / l_u, n_u);
    y_v = filter_v_.step(dx_m / l_v, n_v1, n_v2);
    y_w = filter_w_.step(dx_m / l_w, n_w1, n_w2);
    // H_p: first order with time constant 4b / (pi V), i.e. step pi dx / (4 b).
    y_p = filter_p_.step(kPi * dx_m / (4.0 * b), n_p);
  }

  // MIL-F-8785C 3.7.2.2: q_g = dw_g/dx, r_g = -dv_g/dx, each through 1 / (1 + tau s) with
  // tau = 4b / (pi V) for q and 3b / (pi V) for r. In theta = x / L: d/dx = (1/L) d/dtheta and
  // tau' = tau V / L. On the first call the lag starts at rest (q_g = r_g = 0).
  double q_g = 0.0, r_g = 0.0;
  if (!first) {
    q_g = in.sigma_mps.z() / l_w * derivative_q_.step(y_w, dx_m / l_w, 4.0 * b / (kPi * l_w));
    r_g = -in.sigma_mps.y() / l_v * derivative_r_.step(y_v, dx_m / l_v, 3.0 * b / (kPi * l_v));
  }

  out_.linear_turbulence_B_mps =
      Eigen::Vector3d(in.sigma_mps.x() * y_u, in.sigma_mps.y() * y_v, in.sigma_mps.z() * y_w);
  out_.turbulence_rates_B_radps = Eigen::Vector3d(in.sigma_p_radps * y_p, q_g, r_g);
}

Eigen::Vector3d WindModel::gust_value(const GustParams& g, double x_m) const {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double d = g.length_m[i];
    const double a = g.amplitude_mps[i];
    // MIL-F-8785C 3.7.5: v = V_m / 2 (1 - cos(pi x / d_m)), peak V_m at x = d_m.
    if (x_m <= d) {
      v[i] = 0.5 * a * (1.0 - std::cos(kPi * x_m / d));
    } else if (g.shape == GustShape::kRampHold) {
      v[i] = a;
    } else if (x_m < 2.0 * d) {
      v[i] = 0.5 * a * (1.0 - std::cos(kPi * x_m / d));
    }
  }
  return v;
}

const WindSample& WindModel::step(std::int64_t k, double altitude_m, double airspeed_mps,
                                  const Eigen::Quaterniond& q_NB) {
  assert(!started_ || k == out_.step + 1);
  const bool first = !started_;
  started_ = true;

  bool valid = true;
  double v_mps = airspeed_mps;
  if (!std::isfinite(v_mps)) {
    valid = false;
    v_mps = 0.0;
  }
  if (v_mps < 0.0) v_mps = 0.0;
  if (!std::isfinite(altitude_m)) valid = false;  // intensity() floors it

  Eigen::Matrix3d R_NB = Eigen::Matrix3d::Identity();
  const double q_norm2 = q_NB.squaredNorm();
  if (std::isfinite(q_norm2) && q_norm2 > 0.0) {
    R_NB = Eigen::Quaterniond(q_NB.coeffs() / std::sqrt(q_norm2)).toRotationMatrix();
  } else {
    valid = false;
  }

  if (!first) distance_m_ += 0.5 * (last_airspeed_mps_ + v_mps) * dt_s_;
  last_airspeed_mps_ = v_mps;

  out_.step = k;
  out_.inputs_valid = valid;
  if (params_.dryden.enabled) {
    step_turbulence(altitude_m, v_mps, first);
  } else {
    out_.linear_turbulence_B_mps.setZero();
    out_.turbulence_rates_B_radps.setZero();
  }

  Eigen::Vector3d gust_N = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < gust_states_.size(); ++i) {
    GustState& s = gust_states_[i];
    if (!s.started) {
      if (k < s.start_step) continue;  // exactly zero before the start
      s.started = true;
      s.start_distance_m = distance_m_;
    }
    const GustParams& g = params_.gusts[i];
    const Eigen::Vector3d v = gust_value(g, distance_m_ - s.start_distance_m);
    gust_N += (g.frame == GustFrame::kBody) ? Eigen::Vector3d(R_NB * v) : v;
  }
  out_.gust_N_mps = gust_N;
  out_.wind_N_mps = params_.constant_N_mps + gust_N + R_NB * out_.linear_turbulence_B_mps;
  return out_;
}

}  // namespace fdisim::model
