// SPDX-License-Identifier: MIT
#include "diagnosis/mmae/turbulence_noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fdisim::diagnosis {

namespace {
constexpr double kPi = 3.14159265358979323846;

int state_index(const numerics::LinearModel& m, const std::string& name) {
  const auto it = std::find(m.state_names.begin(), m.state_names.end(), name);
  return it == m.state_names.end() ? -1 : static_cast<int>(it - m.state_names.begin());
}
}  // namespace

model::DrydenIntensity dryden_intensity(double w20_mps, double altitude_m, double wingspan_m) {
  model::WindParams w;
  w.dryden.enabled = true;
  w.dryden.wind_speed_20ft_mps = w20_mps;
  w.dryden.wingspan_m = wingspan_m;
  return model::WindModel(w).intensity(altitude_m);
}

void add_turbulence(const TurbulenceNoise& t, Eigen::MatrixXd& Gv, Eigen::MatrixXd& Rv,
                    Eigen::MatrixXd& Rr) {
  const Eigen::Index n = Gv.rows(), nv = Gv.cols(), p = Rr.rows();
  if ((t.process.size() != 0 && (t.process.rows() != n || t.process.cols() != n)) ||
      (t.measurement.size() != 0 && (t.measurement.rows() != p || t.measurement.cols() != p))) {
    throw std::invalid_argument("turbulence: expected a " + std::to_string(n) + "x" +
                                std::to_string(n) + " process and " + std::to_string(p) + "x" +
                                std::to_string(p) + " measurement noise (or empty)");
  }
  if (t.process.size() != 0) {
    Eigen::MatrixXd G(n, nv + n), R = Eigen::MatrixXd::Zero(nv + n, nv + n);
    G << Gv, Eigen::MatrixXd::Identity(n, n);
    R.topLeftCorner(nv, nv) = Rv;
    R.bottomRightCorner(n, n) = t.process;
    Gv = std::move(G);
    Rv = std::move(R);
  }
  if (t.measurement.size() != 0) Rr += t.measurement;
}

TurbulenceNoise turbulence_noise(const numerics::LinearModel& m, const Normalization& norm,
                                 const model::DrydenIntensity& d, double V, double b, double ts_s) {
  if (!(V > 0.0) || !(b > 0.0) || !(ts_s > 0.0)) {
    throw std::invalid_argument("turbulence_noise: expected airspeed, wingspan and ts > 0");
  }
  const Eigen::Index n = m.states(), p = m.outputs();
  Eigen::MatrixXd Qc = Eigen::MatrixXd::Zero(n, n);  // continuous intensity, physical
  // u, v, w as air-relative velocities: a gust component of rms sigma, tau = L / V enters as
  // -d(x_g)/dt, white of intensity 2 sigma^2 / tau.
  const std::array<const char*, 3> uvw = {"u_mps", "v_mps", "w_mps"};
  for (int j = 0; j < 3; ++j) {
    const int i = state_index(m, uvw[static_cast<std::size_t>(j)]);
    if (i < 0) continue;
    const double sigma = d.sigma_mps(j), tau = d.scale_length_m(j) / V;
    Qc(i, i) += 2.0 * sigma * sigma / tau;
  }
  TurbulenceNoise out;
  out.measurement = Eigen::MatrixXd::Zero(p, p);
  // p_g (tau = 4 b / (pi V)) enters the roll damping as L_p (p - p_g). Where the damping is
  // fast (|L_p| tau not small) p follows p_g through the lag 1 / (1 + s / |L_p|): every output
  // that reads p sees p_g so filtered, of variance sigma_p^2 |L_p| tau / (1 + |L_p| tau), taken
  // as measurement noise common to those outputs; what integrates p (the kinematic rows of
  // A's p column) gets it as process noise of intensity 2 sigma_p^2 tau.
  const int ip = state_index(m, "p_radps");
  if (ip >= 0) {
    const double tau = 4.0 * b / (kPi * V);
    const double lp = std::abs(m.A(ip, ip));
    const double var = d.sigma_p_radps * d.sigma_p_radps * lp * tau / (1.0 + lp * tau);
    Eigen::VectorXd a = m.A.col(ip);
    for (const char* row : {"p_radps", "q_radps", "r_radps"}) {
      const int r = state_index(m, row);
      if (r >= 0) a(r) = 0.0;  // the moment equations: the fast part, in the outputs
    }
    Qc += a * a.transpose() * (2.0 * d.sigma_p_radps * d.sigma_p_radps * tau);
    const Eigen::VectorXd ty_inv =
        norm.y_scale.size() ? norm.y_scale.cwiseInverse().eval() : Eigen::VectorXd::Ones(p).eval();
    const Eigen::VectorXd c = ty_inv.asDiagonal() * m.C.col(ip);
    out.measurement = c * c.transpose() * var;
  }
  const Eigen::VectorXd tx_inv =
      norm.x_scale.size() ? norm.x_scale.cwiseInverse().eval() : Eigen::VectorXd::Ones(n).eval();
  out.process = tx_inv.asDiagonal() * Qc * tx_inv.asDiagonal() * ts_s;
  return out;
}

}  // namespace fdisim::diagnosis
