// SPDX-License-Identifier: MIT
#include "components/msg_convert.h"

#include <stdexcept>

#include "components/sample_checks.h"

namespace fdisim::convert {

static_assert(model::kMaxSurfaces == msg::MAX_SURFACES, "idl and plant disagree on surfaces");
static_assert(model::kMaxExtraSensors == msg::MAX_EXTRA_SENSORS, "idl and plant disagree");
static_assert(model::kMaxSensors == msg::MAX_SENSORS, "idl and plant disagree on sensors");
static_assert(plant::kMaxFaultEventsPerStep == msg::MAX_FAULT_EVENTS, "idl and plant disagree");

namespace {

template <std::size_t N>
void put(std::array<double, N>& dst, const Eigen::Vector3d& v) {
  static_assert(N == 3);
  dst = {v.x(), v.y(), v.z()};
}

Eigen::Vector3d get(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

template <std::size_t N>
std::uint16_t put_surfaces(std::array<double, N>& dst, const model::SurfaceVector& v) {
  if (v.size() > static_cast<Eigen::Index>(N)) throw std::length_error("too many surfaces");
  dst.fill(0.0);
  for (Eigen::Index i = 0; i < v.size(); ++i) dst[static_cast<std::size_t>(i)] = v[i];
  return static_cast<std::uint16_t>(v.size());
}

}  // namespace

void to_msg(const plant::AircraftPlant::Output& truth, msg::AircraftState& out) {
  const auto& x = truth.state;
  put(out.position_N_m(), x.position_N_m);
  put(out.velocity_B_mps(), x.velocity_B_mps);
  out.q_NB() = {x.q_NB.w(), x.q_NB.x(), x.q_NB.y(), x.q_NB.z()};
  put(out.omega_B_radps(), x.omega_B_radps);
  put(out.euler_rad(), truth.euler_rad);
  put(out.specific_force_B_mps2(), truth.specific_force_B_mps2);
  out.airspeed_mps(truth.air.airspeed_mps);
  out.alpha_rad(truth.air.alpha_rad);
  out.beta_rad(truth.air.beta_rad);
}

void to_msg(const plant::AircraftPlant::Output& truth, msg::SurfaceDeflections& out) {
  out.count(put_surfaces(out.deflection_rad(), truth.deflection_rad));
  out.throttle(truth.throttle);
}

void to_msg(const plant::AircraftPlant::Output& truth, int active_faults, msg::FaultTruth& out) {
  const auto n = static_cast<std::size_t>(truth.deflection_rad.size());
  out.count(static_cast<std::uint16_t>(n));
  for (std::size_t i = 0; i < out.surface_faulty().size(); ++i) {
    const bool used = i < n;
    out.surface_faulty()[i] = used && ((truth.stuck_mask >> i) & 1u) != 0;
    out.surface_fault_kind()[i] = used ? static_cast<std::uint8_t>(truth.fault_kind[i]) : 0;
    out.surface_effectiveness()[i] =
        used && truth.effectiveness.size() == static_cast<Eigen::Index>(n)
            ? truth.effectiveness[static_cast<Eigen::Index>(i)]
            : 1.0;
  }
  out.active_faults(static_cast<std::uint32_t>(active_faults));
}

void to_msg(const model::SensorReadings& r, msg::SensorReadings& out) {
  put(out.gyro_B_radps(), r.gyro_B_radps);
  put(out.accel_B_mps2(), r.accel_B_mps2);
  out.airspeed_mps(r.airspeed_mps);
  out.alpha_rad(r.alpha_rad);
  out.beta_rad(r.beta_rad);
  put(out.euler_rad(), r.euler_rad);
  out.altitude_m(r.altitude_m);
}

void to_msg(const control::Autopilot::Output& command, msg::ActuatorCommands& out) {
  out.count(put_surfaces(out.command_rad(), command.command_rad));
  out.throttle_cmd(command.throttle_cmd);
}

void to_msg(const model::SensorReadings& r, const std::vector<plant::ExtraSensor>& extra,
            msg::RedundantSensorReadings& out) {
  const std::size_t n = static_cast<std::size_t>(r.extra_count);
  if (n > out.value().size() || n != extra.size()) throw std::length_error("redundant sensors");
  out.count(static_cast<std::uint16_t>(n));
  out.channel().fill(0);
  out.value().fill(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    out.channel()[i] = static_cast<std::uint8_t>(extra[i].channel);
    out.value()[i] = r.extra_value[i];
  }
}

void to_msg(const plant::SensorFaultTruth& t, msg::SensorFaultTruth& out) {
  out.count(static_cast<std::uint16_t>(t.sensor_count));
  for (std::size_t i = 0; i < out.fault_kind().size(); ++i) {
    out.fault_kind()[i] = static_cast<std::uint8_t>(t.kind[i]);
    out.fault_error()[i] = t.error[i];
  }
  out.active_faults(static_cast<std::uint32_t>(t.active));
}

void to_msg(const std::vector<plant::FaultEvent>& events, msg::FaultEvents& out) {
  if (events.size() > out.began().size()) throw std::length_error("too many fault events");
  out.count(static_cast<std::uint16_t>(events.size()));
  out.fault_index().fill(0);
  out.target().fill(0);
  out.target_index().fill(0);
  out.kind().fill(0);
  out.began().fill(false);
  for (std::size_t i = 0; i < events.size(); ++i) {
    const plant::FaultEvent& e = events[i];
    out.fault_index()[i] = static_cast<std::uint16_t>(e.index);
    out.target()[i] = static_cast<std::uint8_t>(e.target);
    out.target_index()[i] = static_cast<std::uint16_t>(e.target_index);
    out.kind()[i] = e.kind;
    out.began()[i] = e.began;
  }
}

void to_msg(const model::WindSample& w, msg::Wind& out) {
  put(out.wind_N_mps(), w.wind_N_mps);
  put(out.gust_N_mps(), w.gust_N_mps);
  put(out.linear_turbulence_B_mps(), w.linear_turbulence_B_mps);
  put(out.turbulence_rates_B_radps(), w.turbulence_rates_B_radps);
  out.inputs_valid(w.inputs_valid);
}

plant::AircraftPlant::Output truth_from_msg(const msg::AircraftState& s) {
  plant::AircraftPlant::Output truth;
  truth.step = static_cast<std::int64_t>(s.header().step());
  truth.state.position_N_m = get(s.position_N_m());
  truth.state.velocity_B_mps = get(s.velocity_B_mps());
  truth.state.q_NB = Eigen::Quaterniond(s.q_NB()[0], s.q_NB()[1], s.q_NB()[2], s.q_NB()[3]);
  truth.state.omega_B_radps = get(s.omega_B_radps());
  truth.euler_rad = get(s.euler_rad());
  truth.specific_force_B_mps2 = get(s.specific_force_B_mps2());
  truth.air.airspeed_mps = s.airspeed_mps();
  truth.air.alpha_rad = s.alpha_rad();
  truth.air.beta_rad = s.beta_rad();
  return truth;
}

control::AutopilotMeasurement measurement_from_msg(const msg::SensorReadings& r) {
  control::AutopilotMeasurement y;
  y.omega_B_radps = get(r.gyro_B_radps());
  y.euler_rad = get(r.euler_rad());
  y.airspeed_mps = r.airspeed_mps();
  y.altitude_m = r.altitude_m();
  y.beta_rad = r.beta_rad();
  y.accel_B_mps2 = get(r.accel_B_mps2());
  return y;
}

plant::AircraftPlant::Input plant_input_from_msg(const msg::ActuatorCommands& c) {
  plant::AircraftPlant::Input in;
  const int n = components::checked_count(c.count(), c.command_rad().size(), "actuator_commands");
  in.command_rad.resize(n);
  for (int i = 0; i < n; ++i) in.command_rad[i] = c.command_rad()[static_cast<std::size_t>(i)];
  in.throttle_cmd = c.throttle_cmd();
  return in;
}

}  // namespace fdisim::convert
