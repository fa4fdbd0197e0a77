// SPDX-License-Identifier: MIT
// Kind `sfdi`: the SFDI observer (diagnosis/sfdi, README "SFDI observer"). Its params are the
// table and presets of diagnosis/sfdi/sfdi_config.h (`fdisim describe sfdi`); `weights` is
// relative to the folder of the file that wrote this diagnoser (the scenario's or a base's).
// Runs at the base rate (rate_hz = base_rate_hz) and decimates to its 0.1 s step itself.
#include "config/diagnosers/sfdi_kind.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "config/field_visitors.h"
#include "diagnosis/sfdi/sfdi_config.h"
#include "diagnosis/sfdi/sfdi_diagnoser.h"
#include "diagnosis/sfdi/weights_file.h"

namespace fdisim::config {
namespace {

namespace sfdi = diagnosis::sfdi;

constexpr std::int64_t kObserverDt_ns = 100'000'000;  // sfdi::kObserverDt_s

std::unique_ptr<diagnosis::Diagnoser> make_sfdi(MapReader& p, const DiagnoserContext& c) {
  const sfdi::SfdiConfig config = read_preset_fields(p, sfdi::sfdi_presets());
  const std::optional<Value> weights = p.find("weights");
  p.finish();
  if (config.heading_aiding && !config.attitude_aiding)
    p.fail("heading_aiding needs attitude_aiding");
  if (c.spec.rate_divider != 1) {
    p.fail(
        "sfdi runs at the base rate (rate_hz = base_rate_hz) and decimates to its 0.1 s "
        "step itself");
  }
  if (kObserverDt_ns % c.scenario.dt_ns != 0) {
    p.fail("sfdi needs a base step that divides its 0.1 s observer step");
  }
  if (!c.trim) return nullptr;

  sfdi::SfdiDiagnoser::Params d;
  d.decimation = static_cast<int>(kObserverDt_ns / c.scenario.dt_ns);
  d.observer = sfdi::observer_params(config, c.aircraft(), c.scenario.trim, d.decimation);
  if (!config.weights.empty()) {
    // Relative to the file that wrote this diagnoser (a base's, possibly).
    const std::string& written_in =
        c.spec.source_file.empty() ? c.scenario.source_path : c.spec.source_file;
    const std::filesystem::path path =
        std::filesystem::path(written_in).parent_path() / config.weights;
    try {
      d.observer.weights = sfdi::read_weights_file(path.string());
    } catch (const std::exception& e) {
      weights->fail("weights file " + path.string() + ": " + e.what());
    }
  }
  return std::make_unique<sfdi::SfdiDiagnoser>(std::move(d));
}

}  // namespace

DiagnoserKind sfdi_kind() {
  DiagnoserKind k;
  k.kind = "sfdi";
  k.description = "SFDI observer: integrator-augmented EKF, sensor faults (Ariola et al. 2015)";
  k.excites = false;
  k.make = make_sfdi;
  k.names = [](MapReader& params, const DiagnoserContext& context) {
    (void)make_sfdi(params, DiagnoserContext{context.scenario, context.spec, nullptr});
    return sfdi::SfdiDiagnoser::names({});  // checked above; the names do not depend on them
  };
  k.params = table_params(sfdi::sfdi_presets());
  k.plots = {
      {"weighted residual, air data [-]",
       {"weighted.airspeed", "weighted.alpha", "weighted.beta", "threshold"},
       1.0},
      {"weighted residual, gyros [-]",
       {"weighted.p", "weighted.q", "weighted.r", "threshold"},
       1.0},
      {"weighted residual, accelerometers [-]",
       {"weighted.ax", "weighted.ay", "weighted.az", "threshold"},
       1.0},
      {"integrators, air data [m/s, rad]",
       {"residual.airspeed", "residual.alpha", "residual.beta"},
       1.0},
      {"integrators, gyros [deg/s]", {"residual.p", "residual.q", "residual.r"}, 180.0 / M_PI},
      {"integrators, accelerometers [m/s^2]", {"residual.ax", "residual.ay", "residual.az"}, 1.0},
  };
  return k;
}

}  // namespace fdisim::config
