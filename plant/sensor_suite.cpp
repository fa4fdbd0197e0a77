// SPDX-License-Identifier: MIT
#include "plant/sensor_suite.h"
#include "numerics/units.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace fdisim::plant {
namespace {

using fdisim::numerics::kPi;

void require_sigma(const char* field, double sigma) {
  if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
    std::ostringstream msg;
    msg << "sensors.noise." << field << " must be >= 0 and finite, found " << sigma;
    throw std::invalid_argument(msg.str());
  }
}

const SensorSuite::Params& validated(const SensorSuite::Params& p) {
  const model::SensorNoise& n = p.noise;
  require_sigma("gyro_radps", n.gyro_radps);
  require_sigma("accel_mps2", n.accel_mps2);
  require_sigma("airspeed_mps", n.airspeed_mps);
  require_sigma("alpha_rad", n.alpha_rad);
  require_sigma("beta_rad", n.beta_rad);
  require_sigma("attitude_rad", n.attitude_rad);
  require_sigma("altitude_m", n.altitude_m);
  if (p.dt_ns <= 0) {
    throw std::invalid_argument("sensors.dt_ns must be > 0, found " + std::to_string(p.dt_ns));
  }
  if (p.extra.size() > static_cast<std::size_t>(model::kMaxExtraSensors)) {
    throw std::invalid_argument("sensors.extra must have at most " +
                                std::to_string(model::kMaxExtraSensors) + " sensors, found " +
                                std::to_string(p.extra.size()));
  }
  for (std::size_t i = 0; i < p.extra.size(); ++i) {
    const ExtraSensor& e = p.extra[i];
    const std::string field = "sensors.extra[" + std::to_string(i) + "]";
    if (e.name.empty()) throw std::invalid_argument(field + ".name must not be empty");
    if (sensor_index({p.extra.begin(), p.extra.begin() + static_cast<std::ptrdiff_t>(i)}, e.name) >=
        0) {
      throw std::invalid_argument(field + ".name must differ from the channel names and the " +
                                  "other sensors, found '" + e.name + "'");
    }
    if (static_cast<int>(e.channel) >= model::kSensorChannelCount) {
      throw std::invalid_argument(field + ".channel must be a channel");
    }
    require_sigma(("extra[" + std::to_string(i) + "].sigma").c_str(), e.sigma);
  }
  const int n_sensors = model::kSensorChannelCount + static_cast<int>(p.extra.size());
  for (std::size_t i = 0; i < p.faults.size(); ++i) {
    const SensorFault& f = p.faults[i];
    std::ostringstream field;
    field << "sensors.faults[" << i << "]";
    auto bad = [&](const std::string& what) {
      throw std::invalid_argument(field.str() + "." + what);
    };
    if (f.sensor < 0 || f.sensor >= n_sensors) {
      bad("sensor must be an index in [0, " + std::to_string(n_sensors) + "), found " +
          std::to_string(f.sensor));
    }
    if (f.start_step < 0) bad("start_step must be >= 0, found " + std::to_string(f.start_step));
    if (f.end_step <= f.start_step) bad("end_step must be > start_step");
    const bool finite = std::isfinite(f.value) && std::isfinite(f.rate_per_s) &&
                        std::isfinite(f.offset) && std::isfinite(f.amplitude) &&
                        std::isfinite(f.omega_radps) && std::isfinite(f.phase_rad);
    if (!finite) bad("magnitudes must be finite");
    if (f.kind == SensorFaultKind::none) bad("kind must be a fault kind, found none");
    if (f.kind == SensorFaultKind::hard_failure && !(f.sigma >= 0.0 && std::isfinite(f.sigma))) {
      bad("sigma must be >= 0 and finite");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const SensorFault& g = p.faults[j];
      if (g.sensor == f.sensor && f.start_step < g.end_step && g.start_step < f.end_step) {
        bad("window must not overlap sensors.faults[" + std::to_string(j) + "] on the same sensor");
      }
    }
  }
  return p;
}

// To (-pi, pi]; std::remainder is exact, so this does not depend on the libm.
double wrap_pi(double angle_rad) {
  double a = std::remainder(angle_rad, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace

int sensor_index(const std::vector<ExtraSensor>& extra, std::string_view name) {
  for (int i = 0; i < model::kSensorChannelCount; ++i) {
    if (model::kSensorChannelNames[static_cast<std::size_t>(i)] == name) return i;
  }
  for (std::size_t i = 0; i < extra.size(); ++i) {
    if (extra[i].name == name) return model::kSensorChannelCount + static_cast<int>(i);
  }
  return -1;
}

SensorSuite::SensorSuite(const Params& params)
    : params_(validated(params)), rng_(params.seed), fault_rng_(params.fault_seed) {
  extra_rng_.reserve(params_.extra.size());
  for (const ExtraSensor& e : params_.extra) extra_rng_.emplace_back(e.seed);
  truth_.sensor_count = sensor_count();
  latched_.fill(-1);
}

model::SensorChannel SensorSuite::channel_of(int sensor) const {
  if (sensor < model::kSensorChannelCount) return static_cast<model::SensorChannel>(sensor);
  return params_.extra[static_cast<std::size_t>(sensor - model::kSensorChannelCount)].channel;
}

double SensorSuite::apply_fault(int fault, int sensor, double healthy, std::int64_t k) {
  const SensorFault& f = params_.faults[static_cast<std::size_t>(fault)];
  const std::size_t si = static_cast<std::size_t>(sensor);
  switch (f.kind) {
    case SensorFaultKind::bias:
      return healthy + f.value;  // SFDI Table 3, bias step
    case SensorFaultKind::drift: {
      // SFDI Table 3, drift ramp; time since the start from integers.
      const double since_s = static_cast<double>((k - f.start_step) * params_.dt_ns) * 1e-9;
      return healthy + f.rate_per_s * since_s;
    }
    case SensorFaultKind::stuck:
      if (latched_[si] != fault) {
        latched_[si] = fault;
        held_[si] = has_last_ ? last_output_[si] : healthy;
      }
      return held_[si];
    case SensorFaultKind::hard_failure:
      return f.sigma * fault_rng_.normal();  // Rupp sec. 3.4: unbiased white noise only
    case SensorFaultKind::signal: {
      const double t_s = static_cast<double>(k * params_.dt_ns) * 1e-9;
      const double s = f.offset + f.amplitude * std::sin(f.omega_radps * t_s + f.phase_rad);
      return f.mode == SignalMode::replace ? s : healthy + s;  // Rupp Eq. 4.4 for replace
    }
    case SensorFaultKind::none:
      break;
  }
  return healthy;
}

model::SensorReadings SensorSuite::step(const AircraftPlant::Output& truth) {
  model::SensorReadings r;
  r.gyro_B_radps = truth.state.omega_B_radps;
  r.accel_B_mps2 = truth.specific_force_B_mps2;
  r.airspeed_mps = truth.air.airspeed_mps;
  r.alpha_rad = truth.air.alpha_rad;
  r.beta_rad = truth.air.beta_rad;
  r.euler_rad = truth.euler_rad;
  r.altitude_m = -truth.state.position_N_m.z();
  const model::SensorReadings ideal = r;

  if (params_.noise_enabled) {
    // Draw order fixed by the header: gyro xyz, accel xyz, airspeed, alpha, beta, roll,
    // pitch, yaw, altitude.
    const model::SensorNoise& s = params_.noise;
    for (int i = 0; i < 3; ++i) r.gyro_B_radps[i] += s.gyro_radps * rng_.normal();
    for (int i = 0; i < 3; ++i) r.accel_B_mps2[i] += s.accel_mps2 * rng_.normal();
    r.airspeed_mps += s.airspeed_mps * rng_.normal();
    r.alpha_rad += s.alpha_rad * rng_.normal();
    r.beta_rad += s.beta_rad * rng_.normal();
    for (int i = 0; i < 3; ++i) r.euler_rad[i] += s.attitude_rad * rng_.normal();
    r.altitude_m += s.altitude_m * rng_.normal();
  }
  const int n_extra = static_cast<int>(params_.extra.size());
  r.extra_count = n_extra;
  for (int i = 0; i < n_extra; ++i) {
    const ExtraSensor& e = params_.extra[static_cast<std::size_t>(i)];
    double v = model::channel_value(ideal, e.channel);
    if (params_.noise_enabled) v += e.sigma * extra_rng_[static_cast<std::size_t>(i)].normal();
    r.extra_value[static_cast<std::size_t>(i)] = v;
  }

  const std::int64_t k = truth.step;
  truth_.kind.fill(SensorFaultKind::none);
  truth_.error.fill(0.0);
  truth_.active = 0;
  if (!params_.faults.empty()) {
    std::array<int, model::kMaxSensors> active;
    active.fill(-1);
    for (std::size_t j = 0; j < params_.faults.size(); ++j) {
      const SensorFault& f = params_.faults[j];
      if (f.active_at(k)) active[static_cast<std::size_t>(f.sensor)] = static_cast<int>(j);
    }
    for (int i = 0; i < sensor_count(); ++i) {
      const std::size_t si = static_cast<std::size_t>(i);
      if (active[si] < 0) {
        latched_[si] = -1;
        continue;
      }
      const SensorFault* f = &params_.faults[static_cast<std::size_t>(active[si])];
      const bool primary = i < model::kSensorChannelCount;
      const std::size_t xi = si - static_cast<std::size_t>(model::kSensorChannelCount);
      const double healthy = primary ? model::channel_value(r, channel_of(i)) : r.extra_value[xi];
      const double faulty = apply_fault(active[si], i, healthy, k);
      if (primary) {
        model::set_channel_value(r, channel_of(i), faulty);
      } else {
        r.extra_value[xi] = faulty;
      }
      truth_.kind[si] = f->kind;
      truth_.error[si] = faulty - healthy;
      ++truth_.active;
    }
  }

  r.euler_rad[2] = wrap_pi(r.euler_rad[2]);
  for (int i = 0; i < n_extra; ++i) {
    const std::size_t xi = static_cast<std::size_t>(i);
    if (params_.extra[xi].channel == model::SensorChannel::yaw) {
      r.extra_value[xi] = wrap_pi(r.extra_value[xi]);
    }
  }
  for (int i = 0; i < sensor_count(); ++i) {
    const std::size_t si = static_cast<std::size_t>(i);
    last_output_[si] =
        i < model::kSensorChannelCount
            ? model::channel_value(r, channel_of(i))
            : r.extra_value[si - static_cast<std::size_t>(model::kSensorChannelCount)];
  }
  has_last_ = true;
  return r;
}

}  // namespace fdisim::plant
