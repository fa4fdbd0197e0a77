// SPDX-License-Identifier: MIT
// Kind `emmae`: Rupp ch. 4, the bank whose failure hypotheses are EKFs estimating the stuck
// position or the failed sensor's output (diagnosis/mmae, README section "MMAE and EMMAE").
#include "config/diagnosers/mmae_kind.h"
#include "config/diagnosers/mmae_setup.h"
#include "diagnosis/mmae/mmae_diagnoser.h"

namespace fdisim::config {
namespace {
using Params = mmae_setup::BankKindParams<diagnosis::Emmae::Params, diagnosis::EmmaeQp>;
}  // namespace

DiagnoserKind emmae_kind() {
  DiagnoserKind kind;
  kind.kind = "emmae";
  kind.description = "EMMAE: EKF bank, lock-in-place position and sensor output (Rupp ch. 4)";
  kind.make = [](MapReader& params,
                 const DiagnoserContext& context) -> std::unique_ptr<diagnosis::Diagnoser> {
    Params k;
    read_fields(params, k);
    params.finish();
    mmae_setup::check_selection(params, context, k.selection);
    const mmae_setup::Selection& sel = k.selection;
    diagnosis::Emmae::Params p = k.bank;
    if (!context.trim) return nullptr;
    mmae_setup::Bank bank = mmae_setup::build_bank(sel, context);
    p.model = bank.model;
    p.normalization = bank.normalization;
    if (sel.matched.rr_from_sensors) p.rr_diag = mmae_setup::sensor_noise_rr(bank, context);
    for (int i : bank.actuator_inputs) p.actuators.push_back({i, k.extra.actuators});
    for (int i : bank.sensor_outputs) p.sensors.push_back({i, k.extra.sensors});
    p.ts_s = static_cast<double>(context.dt_ns()) * 1e-9;
    return std::make_unique<diagnosis::EmmaeDiagnoser>(std::move(p), std::move(bank.map),
                                                       std::move(bank.targets));
  };
  kind.plots = mmae_setup::probability_plots();
  kind.params = table_params(Params{});
  for (const DiagnoserPlot& p : mmae_setup::parameter_plots()) kind.plots.push_back(p);
  return kind;
}

}  // namespace fdisim::config
