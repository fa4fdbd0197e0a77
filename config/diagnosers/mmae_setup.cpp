// SPDX-License-Identifier: MIT
#include "config/diagnosers/mmae_setup.h"

#include <algorithm>
#include <array>

#include "model/aircraft_model.h"
#include "model/linearize.h"
#include "plant/sensor_fault.h"

namespace fdisim::config::mmae_setup {

namespace {

using model::EulerState;

// What both robust presets add to their bank (tuning-emmae.yaml, docs/schemes/emmae.md): the
// evidence margin of 1 nat/s, held verdicts, and light turbulence (MIL-F-8785C W20 7.7 m/s) in
// the filters' model.
template <class KindParams>
void add_robust_evidence(KindParams& p) {
  p.bank.evidence_margin_per_s = 1.0;
  p.bank.declaration.hold = true;
  p.selection.disturbance.design_turbulence_w20_mps = 7.7;
}

// The states of the bank: Rupp's A.8 (p q r q1 q2 u v w) in Euler coordinates.
const std::vector<EulerState> kStates = {EulerState::u,   EulerState::v,    EulerState::w,
                                         EulerState::p,   EulerState::q,    EulerState::r,
                                         EulerState::phi, EulerState::theta};
const std::vector<std::string> kStateNames = {"u_mps",   "v_mps",   "w_mps",   "p_radps",
                                              "q_radps", "r_radps", "phi_rad", "theta_rad"};
// Rupp Eq. A.9 T_x (u 5, v 2, w 1 m/s; p q r 0.1 rad/s; q1 0.02, q2 0.03, i.e. phi ~ 2 q1,
// theta ~ 2 q2 for small angles).
const std::vector<double> kStateScales = {5.0, 2.0, 1.0, 0.1, 0.1, 0.1, 0.04, 0.06};
// Rupp Eq. A.9 T_y carried over to our channels (u 5 -> airspeed 5 m/s, v 2 / w 1 m/s over
// u0 = 38.4 -> beta 0.052 and alpha 0.026 rad, gyros 0.1 rad/s); the rest are ours.
constexpr std::array<double, model::kSensorChannelCount> kChannelScales = {
    5.0, 0.026, 0.052, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0, 0.04, 0.06, 0.1, 1.0};
constexpr double kSurfaceScale_rad = 0.1;  // Rupp Eq. A.9 T_u
constexpr double kThrottleScale = 0.004;   // Rupp's 1 N thrust of our 250 N maximum

std::vector<std::string> sensor_names(const Scenario& s) {
  std::vector<std::string> names;
  for (const auto& n : model::kSensorChannelNames) names.emplace_back(n);
  for (const ExtraSensorSpec& e : s.sensors.extra) names.push_back(e.name);
  return names;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

// The names under `key` (read by the table), each one of `allowed` and listed once.
void check_names(MapReader& params, const std::string& key, const std::vector<std::string>& allowed,
                 const std::string& what) {
  const std::optional<Value> given = params.find(key);
  if (!given) return;
  std::vector<std::string> names;
  for (const Value& v : given->as_sequence()) {
    const std::string name = v.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      v.fail("unknown " + what + " '" + name + "' (expected one of: " + join(allowed) + ")");
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      v.fail(what + " '" + name + "' listed twice");
    }
    names.push_back(name);
  }
}

// Channel index of a sensor name: a channel, or the channel a redundant sensor measures.
int channel_of(const Scenario& s, const std::string& sensor) {
  for (std::size_t i = 0; i < model::kSensorChannelNames.size(); ++i) {
    if (model::kSensorChannelNames[i] == sensor) return static_cast<int>(i);
  }
  for (const ExtraSensorSpec& e : s.sensors.extra) {
    if (e.name == sensor) return channel_of(s, e.channel);
  }
  return -1;
}

// The observation code of a sensor name (MmaeObservationMap::output_channel).
int observation_code(const Scenario& s, const std::string& sensor) {
  for (std::size_t i = 0; i < s.sensors.extra.size(); ++i) {
    if (s.sensors.extra[i].name == sensor) {
      return diagnosis::MmaeObservationMap::kRedundant + static_cast<int>(i);
    }
  }
  return channel_of(s, sensor);
}

}  // namespace

void check_selection(MapReader& params, const DiagnoserContext& context, Selection& sel) {
  const Scenario& s = context.scenario;
  std::vector<std::string> surfaces;
  for (const auto& p : context.aircraft().surfaces) surfaces.push_back(p.name);
  const std::vector<std::string> sensors = sensor_names(s);
  check_names(params, "actuators", surfaces, "surface");
  check_names(params, "sensors", sensors, "sensor");
  if (sel.actuators.empty() && sel.sensors.empty()) {
    params.fail("expected at least one monitored component in 'actuators' or 'sensors'");
  }
  check_names(params, "outputs", sensors, "sensor");
  if (sel.model == BankModel::thesis) {
    // Rupp Eq. 3.35: the outputs are the model's; the monitored components must be among its
    // inputs and outputs.
    const ThesisLayout layout = thesis_layout(s);
    if (!layout.error.empty()) params.fail(layout.error);
    if (!sel.outputs.empty()) params.fail("'outputs' is fixed by model 'thesis' (Rupp Eq. 3.35)");
    sel.outputs = layout.output_names;
    for (const std::string& a : sel.actuators) {
      if (std::find(layout.input_names.begin(), layout.input_names.end(), a) ==
          layout.input_names.end()) {
        params.fail("actuator '" + a + "' is not an input of model 'thesis' (expected one of: " +
                    join(layout.input_names) + ")");
      }
    }
    for (const std::string& m : sel.sensors) {
      if (std::find(sel.outputs.begin(), sel.outputs.end(), m) == sel.outputs.end()) {
        params.fail("sensor '" + m + "' is not an output of model 'thesis' (expected one of: " +
                    join(sel.outputs) + ")");
      }
    }
  }
  if (sel.outputs.empty()) {
    // Rupp Eq. 3.35: p1 p2 q r1 r2 u v w; here the gyros, the redundant sensors and the air data.
    sel.outputs = {"airspeed", "alpha", "beta", "p", "q", "r"};
    for (const ExtraSensorSpec& e : s.sensors.extra) sel.outputs.push_back(e.name);
  }
  for (const std::string& m : sel.sensors) {
    if (std::find(sel.outputs.begin(), sel.outputs.end(), m) == sel.outputs.end()) {
      sel.outputs.push_back(m);
    }
  }
  if (sel.matched.rr_from_sensors && !s.sensors.noise) {
    params.fail("rr_from_sensors needs sensor noise (components.sensors.noise: true)");
  }
}

namespace {

// MatchedBanks::actuator_lag: each surface input lagged by its actuator's time constant.
void add_actuator_lag(Bank& bank, const model::AircraftParams& aircraft) {
  std::vector<double> tau;
  for (const int surface : bank.map.input_surface) {
    tau.push_back(
        surface < 0 ? 0.0 : aircraft.surfaces[static_cast<std::size_t>(surface)].time_constant_s);
  }
  const int n = bank.model.states();
  bank.model = diagnosis::with_input_lag(bank.model, tau);
  Eigen::VectorXd& x_scale = bank.normalization.x_scale;
  x_scale.conservativeResize(bank.model.states());
  for (std::size_t j = 0, l = 0; j < tau.size(); ++j) {
    // A lag state is the surface's position: the input's scale (Rupp A.9 T_u).
    if (tau[j] > 0.0)
      x_scale(n + static_cast<Eigen::Index>(l++)) =
          bank.normalization.u_scale(static_cast<Eigen::Index>(j));
  }
}

Bank build_model_bank(const Selection& sel, const DiagnoserContext& context);

}  // namespace

Bank build_bank(const Selection& sel, const DiagnoserContext& context) {
  const Scenario& s = context.scenario;
  Bank bank =
      sel.model == BankModel::thesis ? build_thesis_bank(context) : build_model_bank(sel, context);
  const numerics::LinearModel& m = bank.model;
  // Without commands the plant holds its initial (trim) commands.
  bank.map.held_input.assign(m.u_op.data(), m.u_op.data() + m.u_op.size());
  for (const TestInputSpec& t : s.test_inputs) {
    bank.map.test_inputs.push_back({t.surface_index, t.amplitude_rad, t.frequency_radps,
                                    static_cast<double>(t.start_ns) * 1e-9});
  }
  for (const std::string& a : sel.actuators) {
    const auto it = std::find(m.input_names.begin(), m.input_names.end(), a);
    bank.actuator_inputs.push_back(static_cast<int>(it - m.input_names.begin()));
    bank.targets.push_back(a);
  }
  for (const std::string& y : sel.sensors) {
    const auto it = std::find(m.output_names.begin(), m.output_names.end(), y);
    bank.sensor_outputs.push_back(static_cast<int>(it - m.output_names.begin()));
    bank.targets.push_back(y);
  }
  if (sel.matched.actuator_lag) add_actuator_lag(bank, context.aircraft());
  return bank;
}

namespace {

Bank build_model_bank(const Selection& sel, const DiagnoserContext& context) {
  const Scenario& s = context.scenario;
  const model::TrimPoint& trim = *context.trim;
  const model::AircraftModel aircraft(context.aircraft());
  const int surfaces = static_cast<int>(context.aircraft().surfaces.size());

  model::LinearizationOptions options;
  options.states = kStates;
  options.throttle_input = true;
  options.outputs.clear();
  for (int c = 0; c < model::kSensorChannelCount; ++c) {
    options.outputs.push_back(static_cast<model::OutputChannel>(c));
  }
  model::ControlState u0;
  u0.deflection_rad = trim.deflection_rad;
  u0.throttle = trim.throttle;
  const numerics::LinearModel lin = model::linearize(aircraft, trim.state, u0, options);

  Bank bank;
  numerics::LinearModel& m = bank.model;
  const Eigen::Index n = static_cast<Eigen::Index>(kStates.size());
  const Eigen::Index inputs = surfaces + 1;
  const Eigen::Index outputs = static_cast<Eigen::Index>(sel.outputs.size());
  m.A = lin.A;
  m.B = lin.B;
  m.C.resize(outputs, n);
  m.D.resize(outputs, inputs);
  m.state_names = kStateNames;
  m.x_op = lin.x_op;                // the trim's Euler states
  m.input_names = lin.input_names;  // every surface, then "throttle"
  m.u_op = lin.u_op;
  for (int j = 0; j < surfaces; ++j) bank.map.input_surface.push_back(j);
  bank.map.input_surface.push_back(-1);
  m.y_op.resize(outputs);
  bank.normalization.x_scale = Eigen::Map<const Eigen::VectorXd>(kStateScales.data(), n);
  bank.normalization.u_scale = Eigen::VectorXd::Constant(inputs, kSurfaceScale_rad);
  bank.normalization.u_scale(surfaces) = kThrottleScale;
  bank.normalization.y_scale.resize(outputs);
  for (Eigen::Index i = 0; i < outputs; ++i) {
    const std::string& name = sel.outputs[static_cast<std::size_t>(i)];
    const int c = channel_of(s, name);
    m.C.row(i) = lin.C.row(c);
    m.D.row(i) = lin.D.row(c);
    m.y_op(i) = lin.y_op(c);
    m.output_names.push_back(name);
    bank.map.output_channel.push_back(observation_code(s, name));
    bank.normalization.y_scale(i) = kChannelScales[static_cast<std::size_t>(c)];
  }
  return bank;
}

}  // namespace

Eigen::VectorXd sensor_noise_rr(const Bank& bank, const DiagnoserContext& context) {
  const Scenario& s = context.scenario;
  const model::SensorNoise& n = s.sensors.sigma;
  // Per channel, in model::kSensorChannelNames order.
  const std::array<double, model::kSensorChannelCount> channel_sigma = {
      n.airspeed_mps, n.alpha_rad,    n.beta_rad,   n.gyro_radps, n.gyro_radps,
      n.gyro_radps,   n.accel_mps2,   n.accel_mps2, n.accel_mps2, n.attitude_rad,
      n.attitude_rad, n.attitude_rad, n.altitude_m};
  const double V0 = s.trim.airspeed_mps;
  using Map = diagnosis::MmaeObservationMap;
  const std::vector<int>& codes = bank.map.output_channel;
  Eigen::VectorXd rr(static_cast<Eigen::Index>(codes.size()));
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const int code = codes[i];
    double sigma = 0.0;
    if (code >= Map::kBodyVelocity) {
      const int axis = code - Map::kBodyVelocity;  // linearised air data at alpha, beta ~ 0
      sigma = axis == 0 ? n.airspeed_mps : axis == 1 ? V0 * n.beta_rad : V0 * n.alpha_rad;
    } else if (code >= Map::kRedundant) {
      const ExtraSensorSpec& e = s.sensors.extra[static_cast<std::size_t>(code - Map::kRedundant)];
      sigma = e.sigma > 0.0 ? e.sigma
                            : channel_sigma[static_cast<std::size_t>(channel_of(s, e.channel))];
    } else {
      sigma = channel_sigma[static_cast<std::size_t>(code)];
    }
    const double scale = bank.normalization.y_scale(static_cast<Eigen::Index>(i));
    rr(static_cast<Eigen::Index>(i)) = sigma * sigma / (scale * scale);
  }
  return rr;
}

namespace {
const std::vector<std::string> kSurfaces = {"aileron",  "aileron1",  "aileron2",
                                            "elevator", "elevator1", "elevator2",
                                            "rudder",   "rudder1",   "rudder2"};
const std::vector<std::string> kRates = {"p", "p2", "q", "q2", "r", "r2"};
const std::vector<std::string> kAirData = {"airspeed", "alpha", "beta"};

std::vector<std::string> prefixed(const std::string& prefix,
                                  const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& n : names) out.push_back(prefix + n);
  return out;
}
}  // namespace

diagnosis::TurbulenceNoise turbulence_at_trim(const Bank& bank, const DiagnoserContext& context,
                                              double ts_s, double w20_mps) {
  const Scenario& s = context.scenario;
  const double span = context.aircraft().span_m;
  return diagnosis::turbulence_noise(bank.model, bank.normalization,
                                     diagnosis::dryden_intensity(w20_mps, s.trim.altitude_m, span),
                                     s.trim.airspeed_mps, span, ts_s);
}

const std::vector<fields::Preset<MmaeKindParams>>& mmae_presets() {
  static const std::vector<fields::Preset<MmaeKindParams>> presets = [] {
    const MmaeKindParams paper;  // Rupp Eqs. 3.38-3.39, Sec. 3.5
    MmaeKindParams robust = paper;
    add_robust_evidence(robust);
    return std::vector<fields::Preset<MmaeKindParams>>{
        {"robust",
         "the thesis's bank with the evidence margin, held verdicts and light turbulence in the "
         "filters' model (issue 22; docs/schemes/mmae.md)",
         robust},
        {"paper", "Rupp's values (Eqs. 3.38-3.39, Sec. 3.5) and declaration", paper},
    };
  }();
  return presets;
}

const std::vector<fields::Preset<EmmaeKindParams>>& emmae_presets() {
  static const std::vector<fields::Preset<EmmaeKindParams>> presets = [] {
    const EmmaeKindParams paper;  // Rupp Eq. 4.61
    EmmaeKindParams robust = paper;
    robust.selection.matched.rr_from_sensors = true;
    // actuator_lag stays off: on tuning-emmae it changed nothing measurable and cost 1.8x.
    robust.extra.actuators = 1e-6;
    robust.extra.sensors = 1e-6;
    robust.bank.jump_window_steps = 5;
    robust.bank.jump_tail = 0.001;
    robust.bank.jump_qp = 10.0;
    add_robust_evidence(robust);
    return std::vector<fields::Preset<EmmaeKindParams>>{
        {"robust",
         "measured on deploy/campaigns/tuning-emmae.yaml (issue 22; docs/schemes/emmae.md, "
         "Robust preset)",
         robust},
        {"paper", "Rupp's values (Eq. 4.61) and set-up: no matched banks, no jump rule", paper},
    };
  }();
  return presets;
}

std::vector<DiagnoserPlot> probability_plots() {
  std::vector<std::string> actuators = prefixed("p_", kSurfaces);
  actuators.insert(actuators.begin(), "p_no_failure");
  std::vector<std::string> sensors = prefixed("p_", kRates);
  for (const std::string& n : prefixed("p_", kAirData)) sensors.push_back(n);
  sensors.insert(sensors.begin(), "p_no_failure");
  return {{"P (actuator hypotheses)", actuators, 1.0}, {"P (sensor hypotheses)", sensors, 1.0}};
}

std::vector<DiagnoserPlot> parameter_plots() {
  constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
  return {{"stuck position [deg]", prefixed("param_", kSurfaces), kDegPerRad},
          {"failed rate sensor output [deg/s]", prefixed("param_", kRates), kDegPerRad}};
}

}  // namespace fdisim::config::mmae_setup
