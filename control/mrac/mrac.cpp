// SPDX-License-Identifier: MIT
#include "control/mrac/mrac.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "control/mrac/matching.h"

namespace fdisim::control::mrac {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Mrac::Params: " + what);
}

bool is_monic_hurwitz(const Polynomial& p, int degree) {
  return p.degree() == degree && std::abs(p.leading() - 1.0) <= 1e-12 && is_hurwitz(p);
}

int checked_order(const Mrac::Params& p) {
  const int n = p.Lambda.degree() + 1;
  require(n >= 2, "Lambda: expected a monic Hurwitz polynomial of degree >= 1");
  require(is_monic_hurwitz(p.Lambda, n - 1), "Lambda: expected a monic Hurwitz polynomial");
  require(p.P_m.degree() >= 1 && is_monic_hurwitz(p.P_m, p.P_m.degree()),
          "P_m: expected a monic Hurwitz polynomial of degree >= 1");
  require(p.P_m.degree() <= n, "P_m: expected degree <= deg Lambda + 1 (the plant order)");
  require(p.theta_initial.size() == 2 * n + 1 && p.theta_initial.allFinite(),
          "theta_initial: expected " + std::to_string(2 * n + 1) + " finite values, got " +
              std::to_string(p.theta_initial.size()));
  require(p.Gamma_diag.size() == 2 * n + 1 && p.Gamma_diag.allFinite() &&
              (p.Gamma_diag.array() >= 0.0).all(),
          "Gamma_diag: expected " + std::to_string(2 * n + 1) + " values >= 0, got " +
              std::to_string(p.Gamma_diag.size()));
  require(std::isfinite(p.gamma) && p.gamma >= 0.0, "gamma: expected a finite value >= 0");
  require(p.sign_kp == 1.0 || p.sign_kp == -1.0, "sign_kp: expected +1 or -1");
  require(std::isfinite(p.dt_s) && p.dt_s > 0.0, "dt_s: expected a positive step");
  require(std::isfinite(p.dead_zone) && p.dead_zone >= 0.0, "dead_zone: expected a value >= 0");
  require(std::isfinite(p.sigma) && p.sigma >= 0.0, "sigma: expected a value >= 0");
  require(p.theta_ref.size() == 0 || (p.theta_ref.size() == 2 * n + 1 && p.theta_ref.allFinite()),
          "theta_ref: expected none or " + std::to_string(2 * n + 1) + " finite values");
  require(p.theta_min.size() == p.theta_max.size(),
          "theta_min, theta_max: expected both or neither");
  if (p.theta_min.size() > 0) {
    require(p.theta_min.size() == 2 * n + 1 && !p.theta_min.hasNaN() && !p.theta_max.hasNaN() &&
                (p.theta_min.array() <= p.theta_max.array()).all(),
            "theta_min, theta_max: expected " + std::to_string(2 * n + 1) +
                " bounds each with theta_min <= theta_max");
  }
  return n;
}

}  // namespace

Mrac::Mrac(Params params)
    : p_(std::move(params)),
      n_(checked_order(p_)),
      asg_v0_(p_.Lambda, 1, p_.dt_s),
      asg_y_(p_.Lambda, 1, p_.dt_s),
      model_(p_.P_m, 1, p_.dt_s),
      zeta_(p_.P_m, 2 * n_ + 1, p_.dt_s),
      model_v0_(p_.P_m, 1, p_.dt_s) {
  const bool spr = p_.P_m.degree() == 1;  // 1/(s + a), a > 0, is SPR
  require(!(p_.law == AdaptationLaw::kSpr && !spr),
          "law: kSpr needs a reference model of relative degree one (1/P_m SPR)");
  extended_ = p_.law == AdaptationLaw::kExtendedError || (p_.law == AdaptationLaw::kAuto && !spr);
  r_gain_ = p_.unit_dc_reference ? p_.P_m.coeff(0) : 1.0;
  theta_ = p_.theta_initial;
  if (p_.theta_ref.size() == 0) p_.theta_ref = p_.theta_initial;
  project();
  const double k0 = theta_(2 * n_ - 1);  // [theta1 (n-1), theta2 (n-1), theta0, k, theta4]
  if (std::isnan(p_.k1_initial)) {
    require(k0 != 0.0, "k1_initial: expected a value when theta_initial's k is 0");
    k1_ = 1.0 / k0;
  } else {
    require(std::isfinite(p_.k1_initial), "k1_initial: expected a finite value or NaN");
    k1_ = p_.k1_initial;
  }
}

Mrac::Output Mrac::step(const Input& in) {
  const int len = 2 * n_ + 1;
  Output out;
  out.theta = theta_;
  out.k1 = k1_;
  if (!std::isfinite(in.r) || !std::isfinite(in.y)) {
    out.valid = false;
    out.v0 = last_v0_;
    out.omega = Eigen::VectorXd::Zero(len);
    return out;
  }
  const double r = r_gain_ * in.r;  // Eq. 2.12 prefilter (static)

  // Regressor, Eq. 2.38; the ASG states are a(s)/Lambda(s) of past inputs (strictly proper).
  Eigen::VectorXd omega(len);
  omega << asg_v0_.states().col(0), asg_y_.states().col(0), in.y, r, 1.0;
  const double v0 = theta_.dot(omega);  // Eq. 2.19
  out.omega = omega;
  out.v0 = v0;
  out.y_m = model_.first_row()(0);  // Eq. 2.9
  out.e = in.y - out.y_m;           // Eq. 2.42

  Eigen::VectorXd theta_dot = Eigen::VectorXd::Zero(len);
  double k1_dot = 0.0;
  if (extended_) {
    const Eigen::VectorXd zeta = zeta_.first_row();                // Eq. 2.56
    out.e2 = theta_.dot(zeta) - model_v0_.first_row()(0);          // Eq. 2.57
    out.epsilon = out.e + k1_ * out.e2;                            // Eq. 2.51
    const double m2 = 1.0 + zeta.squaredNorm() + out.e2 * out.e2;  // Eq. 2.59 normalisation
    theta_dot = -p_.sign_kp * p_.Gamma_diag.cwiseProduct(zeta) * out.epsilon / m2;  // Eq. 2.59
    // Eq. 2.59, second line (garbled in the text extraction as "rho' = k1' (...)"): since
    // k* is constant, rho' = k1' = -gamma e2 eps / m2.
    k1_dot = -p_.gamma * out.e2 * out.epsilon / m2;
  } else {
    out.epsilon = out.e;
    theta_dot = -p_.sign_kp * p_.Gamma_diag.cwiseProduct(omega) * out.e;  // Lemma 1, Eq. 2.42
  }
  if (std::abs(out.epsilon) <= p_.dead_zone) {  // dead zone (Ioannou & Sun Sec. 8.5.4)
    theta_dot.setZero();
    k1_dot = 0.0;
  }
  if (p_.sigma > 0.0) {  // fixed sigma-modification (Ioannou & Sun Eq. 8.5.14)
    theta_dot -= p_.sigma * p_.Gamma_diag.cwiseProduct(theta_ - p_.theta_ref);
  }
  if (p_.adapt) {
    // Forward Euler at the fixed step: the law's right-hand side uses this step's signals only.
    theta_ += p_.dt_s * theta_dot;
    k1_ += p_.dt_s * k1_dot;
    if (project()) ++projected_steps_;
  }

  asg_v0_.advance(v0);
  asg_y_.advance(in.y);
  model_.advance(r);
  zeta_.advance(omega);
  model_v0_.advance(v0);
  last_v0_ = v0;
  return out;
}

bool Mrac::project() {
  if (p_.theta_min.size() == 0) return false;
  const Eigen::VectorXd before = theta_;
  theta_ = theta_.cwiseMax(p_.theta_min).cwiseMin(p_.theta_max);
  return theta_ != before;
}

std::vector<std::string> Mrac::signal_names() const {
  std::vector<std::string> names{"v0"};
  for (int i = 0; i < n_ - 1; ++i) names.push_back("theta_1_" + std::to_string(i));
  for (int i = 0; i < n_ - 1; ++i) names.push_back("theta_2_" + std::to_string(i));
  for (const char* s : {"theta_0", "k", "theta_4", "y_m", "e", "epsilon", "e2", "k1"}) {
    names.emplace_back(s);
  }
  return names;
}

std::vector<double> Mrac::signal_values(const Output& out) const {
  std::vector<double> v{out.v0};
  for (int i = 0; i < out.theta.size(); ++i) v.push_back(out.theta(i));
  for (double s : {out.y_m, out.e, out.epsilon, out.e2, out.k1}) v.push_back(s);
  return v;
}

}  // namespace fdisim::control::mrac
