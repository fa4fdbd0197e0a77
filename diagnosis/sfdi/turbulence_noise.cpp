// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/turbulence_noise.h"

#include <cmath>
#include <stdexcept>

#include "model/linearize.h"
#include "numerics/units.h"

namespace fdisim::diagnosis::sfdi {
namespace {

using fdisim::numerics::kPi;

}  // namespace

TurbulenceNoise turbulence_noise(const ObserverModel& model, model::DrydenParams dryden,
                                 int samples) {
  if (samples < 100) throw std::invalid_argument("sfdi.turbulence_noise: samples must be >= 100");
  const model::AircraftModel& aircraft = model.aircraft();
  const model::TrimPoint& trim = model.trim();
  dryden.enabled = true;
  dryden.wingspan_m = aircraft.params().span_m;
  const double b = dryden.wingspan_m;
  const model::AirData air0 = aircraft.air_data(trim.state, Eigen::Vector3d::Zero());
  const double V = air0.airspeed_mps;
  const double altitude_m = -trim.state.position_N_m.z();

  // rms of the plant's turbulence at this condition (attitude held at trim).
  model::WindParams wp;
  wp.dryden = dryden;
  wp.seed = 0x5fd1;
  model::WindModel wind(wp);
  Eigen::Matrix<double, 6, 1> sum_sq = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = 0; k < samples; ++k) {
    const model::WindSample& s = wind.step(k, altitude_m, V, trim.state.q_NB);
    Eigen::Matrix<double, 6, 1> x;
    x << s.linear_turbulence_B_mps, s.turbulence_rates_B_radps;
    sum_sq += x.cwiseProduct(x);
  }
  TurbulenceNoise out;
  out.rms = (sum_sq / samples).cwiseSqrt();

  const Eigen::Vector3d L = wind.intensity(altitude_m).scale_length_m;
  for (int i = 0; i < 3; ++i) {
    out.E(i, i) = 1.0;
    out.intensity[i] = 2.0 * out.rms[i] * out.rms[i] * V / L[i];
  }
  const double tau[3] = {4.0 * b / (kPi * V), 4.0 * b / (kPi * V), 3.0 * b / (kPi * V)};
  for (int i = 0; i < 3; ++i) out.intensity[3 + i] = 2.0 * out.rms[3 + i] * out.rms[3 + i] * tau[i];

  // d f / d omega_g at trim (rows u v w p q r; the Euler kinematics do not see omega_g).
  const model::ControlState u = model.trim_controls();
  for (int j = 0; j < 3; ++j) {
    const double h = 1e-5;
    Eigen::Vector3d dp = Eigen::Vector3d::Zero(), dm = Eigen::Vector3d::Zero();
    dp[j] = h;
    dm[j] = -h;
    const model::RigidBodyDerivative fp =
        aircraft.derivative(trim.state, u, Eigen::Vector3d::Zero(), dp);
    const model::RigidBodyDerivative fm =
        aircraft.derivative(trim.state, u, Eigen::Vector3d::Zero(), dm);
    out.E.block<3, 1>(0, 3 + j) = (fp.velocity_B_mps2 - fm.velocity_B_mps2) / (2.0 * h);
    out.E.block<3, 1>(3, 3 + j) = (fp.omega_B_radps2 - fm.omega_B_radps2) / (2.0 * h);
  }
  return out;
}

}  // namespace fdisim::diagnosis::sfdi
