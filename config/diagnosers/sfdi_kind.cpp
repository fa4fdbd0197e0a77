// SPDX-License-Identifier: MIT
// Kind `sfdi`: the SFDI observer (diagnosis/sfdi, README "SFDI observer").
//   params: {variant: kfi|kf, weights: FILE (relative to the folder of the file that wrote
//            this diagnoser, the scenario's or a base's; absent: L = 1,
//            for tuning runs), model_uncertainty: 0.05, warmup_s: 10, process_noise_scale: 1,
//            design_turbulence_w20_mps: 7.7 (0: no turbulence in the gain design),
//            attitude_aiding: true (roll and pitch as extra outputs, no integrators),
//            heading_aiding: true (the yaw too, psi as a state; needs attitude_aiding)}
// Runs at the base rate (rate_hz = base_rate_hz) and decimates to its 0.1 s step itself.
#include "config/diagnosers/sfdi_kind.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "diagnosis/sfdi/sfdi_diagnoser.h"
#include "diagnosis/sfdi/weights_file.h"

namespace fdisim::config {
namespace {

namespace sfdi = diagnosis::sfdi;

constexpr double kObserverDt_s = 0.1;  // SFDI Sec. 5.1
constexpr std::int64_t kObserverDt_ns = 100'000'000;

std::unique_ptr<diagnosis::Diagnoser> make_sfdi(MapReader& p, const DiagnoserContext& c) {
  const std::string variant = p.choice("variant", {"kfi", "kf"}, "kfi");
  const std::optional<Value> weights = p.find("weights");
  const std::string weights_name = weights ? weights->as<std::string>() : std::string();
  const double uncertainty = p.optional<double>("model_uncertainty", 0.05, in_range(-0.5, 0.5));
  const double warmup_s = p.optional<double>("warmup_s", 10.0, non_negative());
  const double process_scale = p.optional<double>("process_noise_scale", 1.0, positive());
  const bool attitude_aiding = p.optional<bool>("attitude_aiding", true);
  const bool heading_aiding = p.optional<bool>("heading_aiding", true);
  const double design_w20 =
      p.optional<double>("design_turbulence_w20_mps", 7.7, in_range(0.0, 100.0));
  p.finish();
  if (heading_aiding && !attitude_aiding) p.fail("heading_aiding needs attitude_aiding");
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
  sfdi::SfdiObserver::Params& o = d.observer;
  o.aircraft = c.scenario.aircraft;
  o.trim = c.scenario.trim;
  o.dt_s = kObserverDt_s;
  o.variant = variant == "kf" ? sfdi::ObserverVariant::kf : sfdi::ObserverVariant::kfi;
  o.model_uncertainty = uncertainty;
  o.warmup_steps = static_cast<int>(std::lround(warmup_s / kObserverDt_s));
  o.attitude_aiding = attitude_aiding;
  o.heading_aiding = heading_aiding;
  o.gain = sfdi::default_gain_design(kObserverDt_s, d.decimation, attitude_aiding, heading_aiding);
  o.design_turbulence.enabled = design_w20 > 0.0;
  o.design_turbulence.wind_speed_20ft_mps = design_w20;
  o.gain.process_std *= process_scale;
  if (weights) {
    // Relative to the file that wrote this diagnoser (a base's, possibly).
    const std::string& written_in =
        c.spec.source_file.empty() ? c.scenario.source_path : c.spec.source_file;
    const std::filesystem::path path =
        std::filesystem::path(written_in).parent_path() / weights_name;
    try {
      o.weights = sfdi::read_weights_file(path.string());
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
