// SPDX-License-Identifier: MIT
#include "plant/sensor_suite.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fdisim::plant {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require_sigma(const char* field, double sigma) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
    std::ostringstream msg;
    msg << "sensors.noise." << field << " must be >= 0 and finite, found " << sigma;
    throw std::invalid_argument(msg.str());
  }
}

const SensorSuite::Params& validated(const SensorSuite::Params& p) {
  const SensorNoise& n = p.noise;
  require_sigma("gyro_radps", n.gyro_radps);
  require_sigma("accel_mps2", n.accel_mps2);
  require_sigma("airspeed_mps", n.airspeed_mps);
  require_sigma("alpha_rad", n.alpha_rad);
  require_sigma("beta_rad", n.beta_rad);
  require_sigma("attitude_rad", n.attitude_rad);
  require_sigma("altitude_m", n.altitude_m);
  return p;
}

// To (-pi, pi]; std::remainder is exact, so this does not depend on the libm.
double wrap_pi(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace

SensorSuite::SensorSuite(const Params& params) : params_(validated(params)), rng_(params.seed) {}

SensorReadings SensorSuite::step(const AircraftPlant::Output& truth) {
  SensorReadings r;
  r.gyro_B_radps = truth.state.omega_B_radps;
  r.accel_B_mps2 = truth.specific_force_B_mps2;
  r.airspeed_mps = truth.air.airspeed_mps;
  r.alpha_rad = truth.air.alpha_rad;
  r.beta_rad = truth.air.beta_rad;
  r.euler_rad = truth.euler_rad;
  r.altitude_m = -truth.state.position_N_m.z();

  if (params_.noise_enabled) {
    // Draw order fixed by the header: gyro xyz, accel xyz, airspeed, alpha, beta, roll,
    // pitch, yaw, altitude.
    const SensorNoise& s = params_.noise;
    for (int i = 0; i < 3; ++i) r.gyro_B_radps[i] += s.gyro_radps * rng_.normal();
    for (int i = 0; i < 3; ++i) r.accel_B_mps2[i] += s.accel_mps2 * rng_.normal();
    r.airspeed_mps += s.airspeed_mps * rng_.normal();
    r.alpha_rad += s.alpha_rad * rng_.normal();
    r.beta_rad += s.beta_rad * rng_.normal();
    for (int i = 0; i < 3; ++i) r.euler_rad[i] += s.attitude_rad * rng_.normal();
    r.altitude_m += s.altitude_m * rng_.normal();
  }
  r.euler_rad[2] = wrap_pi(r.euler_rad[2]);
  return r;
}

}  // namespace fdisim::plant
