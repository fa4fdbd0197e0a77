// SPDX-License-Identifier: MIT
// Kind `emmae`: Rupp ch. 4, the bank whose failure hypotheses are EKFs estimating the stuck
// position or the failed sensor's output (diagnosis/mmae, docs/schemes/emmae.md).
#include "config/diagnosers/mmae_kind.h"

#include <optional>
#include <utility>

#include "config/diagnosers/mmae_setup.h"
#include "diagnosis/mmae/mmae_diagnoser.h"

namespace fdisim::config {
namespace {

using Params = mmae_setup::BankKindParams<diagnosis::Emmae::Params, diagnosis::EmmaeQp>;

struct Built {
  diagnosis::Emmae::Params params;
  mmae_setup::Bank bank;
};

// The bank's Params from the kind's params (finish() called); nullopt while only validating.
std::optional<Built> emmae_params(MapReader& params, const DiagnoserContext& context) {
  Params k;
  read_fields(params, k);
  params.finish();
  mmae_setup::check_selection(params, context, k.selection);
  const mmae_setup::Selection& sel = k.selection;
  if (!context.trim) return std::nullopt;
  Built b{k.bank, mmae_setup::build_bank(sel, context)};
  diagnosis::Emmae::Params& p = b.params;
  p.model = b.bank.model;
  p.normalization = b.bank.normalization;
  if (sel.matched.rr_from_sensors) p.rr_diag = mmae_setup::sensor_noise_rr(b.bank, context);
  for (int i : b.bank.actuator_inputs) p.actuators.push_back({i, k.extra.actuators});
  for (int i : b.bank.sensor_outputs) p.sensors.push_back({i, k.extra.sensors});
  p.ts_s = static_cast<double>(context.dt_ns()) * 1e-9;
  return b;
}

}  // namespace

DiagnoserKind emmae_kind() {
  DiagnoserKind kind;
  kind.kind = "emmae";
  kind.description = "EMMAE: EKF bank, lock-in-place position and sensor output (Rupp ch. 4)";
  kind.make = [](MapReader& params,
                 const DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
    std::optional<Built> b = emmae_params(params, context);
    if (!b) return nullptr;
    return std::make_unique<diagnosis::EmmaeDiagnoser>(std::move(b->params), std::move(b->bank.map),
                                                       std::move(b->bank.targets));
  };
  kind.names = [](MapReader& params, const DiagnoserContext& context) {
    std::optional<Built> b = emmae_params(params, context);
    return diagnosis::EmmaeDiagnoser::names(b.value().params, std::move(b->bank.targets));
  };
  kind.plots = mmae_setup::probability_plots();
  kind.params = table_params(Params{});
  for (const DiagnoserPlot& p : mmae_setup::parameter_plots()) kind.plots.push_back(p);
  return kind;
}

}  // namespace fdisim::config
