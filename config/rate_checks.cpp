// SPDX-License-Identifier: MIT
#include "config/rate_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include <Eigen/Eigenvalues>

#include "model/aircraft_model.h"
#include "model/linearize.h"
#include "model/trim.h"

namespace fdisim::config::detail {
namespace {

std::string number(double x, const char* format) {
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

}  // namespace

double fastest_mode_radps(const Scenario& s) {
  const model::AircraftModel aircraft(s.aircraft);
  model::TrimPoint trim;
  try {
    trim = model::trim_straight_and_level(aircraft, s.trim);
  } catch (const std::exception&) {
    return 0.0;
  }
  model::LinearizationOptions options;
  using E = model::EulerState;
  options.states = {E::u, E::v, E::w, E::p, E::q, E::r, E::phi, E::theta, E::psi};
  options.outputs = {model::OutputChannel::airspeed};
  model::ControlState u0;
  u0.deflection_rad = trim.deflection_rad;
  u0.throttle = trim.throttle;
  const numerics::LinearModel lin = model::linearize(aircraft, trim.state, u0, options);
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(lin.A, false);
  double fastest = 0.0;
  for (Eigen::Index i = 0; i < solver.eigenvalues().size(); ++i) {
    fastest = std::max(fastest, std::abs(solver.eigenvalues()(i)));
  }
  return fastest;
}

void check_rates(MapReader& root, const Scenario& s) {
  const double h_s = static_cast<double>(s.dt_ns) * 1e-9 / s.plant.substeps;
  const double fastest = fastest_mode_radps(s);
  if (h_s * fastest > kMaxStepTimesEigenvalue) {
    const std::optional<Value> rate = root.find("base_rate_hz");
    const std::string why =
        "the plant's RK4 substep of " + number(h_s, "%g") + " s cannot integrate the aircraft's " +
        "fastest mode (|lambda| " + number(fastest, "%.3g") + " 1/s at the trim; h |lambda| " +
        number(h_s * fastest, "%.3g") + " > " + number(kMaxStepTimesEigenvalue, "%g") +
        "): raise base_rate_hz or components.plant.substeps to at least " +
        number(std::ceil(fastest / kMaxStepTimesEigenvalue), "%.0f") + " steps per second in all";
    if (rate) rate->fail(why);
    root.fail(why);
  }
  if (s.recorder.enabled && s.recorder.rate_divider > 0 &&
      s.steps() / s.recorder.rate_divider < 1) {
    const std::string why = "the recorder's rate_divider " +
                            std::to_string(s.recorder.rate_divider) + " records fewer than two " +
                            "rows of this run's " + std::to_string(s.steps() + 1) +
                            " steps: its metrics would mean nothing";
    MapReader components = root.value("components").as_map();
    if (const std::optional<Value> recorder = components.find("recorder")) {
      if (const std::optional<Value> divider = recorder->as_map().find("rate_divider")) {
        divider->fail(why);
      }
      recorder->fail(why);
    }
    root.fail(why);
  }
}

}  // namespace fdisim::config::detail
