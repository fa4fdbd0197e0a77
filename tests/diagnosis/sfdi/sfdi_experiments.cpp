// SPDX-License-Identifier: MIT
// sfdi_experiments: the offline experiments of the SFDI observer (no middleware).
//   sfdi_experiments table4 [WEIGHTS_FILE [SEED [W20]]]   detection delays of the 15 faults vs
//                                                         Table 4 (W20: Dryden intensity, m/s)
//   sfdi_experiments fault-free [WEIGHTS_FILE] [DURATION_S] [SEED]
//   sfdi_experiments kf-vs-kfi [CSV_OUT|-] [PROCESS_NOISE_SCALE]   Fig. 6: 5 deg/s step on p at 10
//   s
// Without a weights file the weights are tuned first (as sfdi_tune does, 2 x 1800 s).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "diagnosis/sfdi/weights_file.h"
#include "sfdi_harness.h"

using namespace fdisim;
namespace sfdi = fdisim::diagnosis::sfdi;

namespace {

sfdi::SfdiWeights weights_from(int argc, char** argv, int index, const sfdi_test::RunSetup& s) {
  if (argc > index) return sfdi::read_weights_file(argv[index]);
  sfdi_test::RunSetup t = s;
  t.duration_s = 1800.0;
  return sfdi_test::tune(t, {1000, 1001}, sfdi_test::kTuningMargin);
}

int table4(int argc, char** argv) {
  sfdi_test::RunSetup s = sfdi_test::default_setup();
  if (argc > 4) s.turbulence_w20_mps = std::stod(argv[4]);
  s.observer.weights = weights_from(argc, argv, 2, s);
  std::printf("%-12s %10s %10s %10s %12s %s\n", "fault", "delay_s", "paper_s", "isolated",
              "diverged_s", "ok");
  int failures = 0;
  for (const sfdi_test::SensorFault& f : sfdi_test::table4_faults(60.0)) {
    s.fault = f;
    s.duration_s = f.start_s + 40.0;
    s.seed = argc > 3 ? std::stoull(argv[3]) : 7;
    const sfdi_test::RunResult r = sfdi_test::run(s);
    const double delay =
        r.detected ? static_cast<double>(sfdi_test::detection_delay_ns(s, r)) * 1e-9 : std::nan("");
    const bool ok = r.detected && !r.false_alarm && r.isolated == f.channel;
    const std::string iso =
        r.isolated >= 0 ? sfdi::SfdiObserver::channel_names()[static_cast<std::size_t>(r.isolated)]
                        : "-";
    const double paper = sfdi_test::paper_delay_s(f.name);
    const bool slower =
        !std::isnan(paper) && sfdi_test::detection_delay_ns(s, r) > std::llround(paper * 1e9);
    std::printf("%-12s %10.1f %10.1f %10s %12.1f %s%s\n", f.name.c_str(), delay,
                sfdi_test::paper_delay_s(f.name), iso.c_str(), r.diverged_time_s - f.start_s,
                ok ? "yes" : "NO", ok && slower ? " (slower than paper)" : "");
    if (!ok) ++failures;
  }
  return failures == 0 ? 0 : 1;
}

int fault_free(int argc, char** argv) {
  sfdi_test::RunSetup s = sfdi_test::default_setup();
  s.observer.weights = weights_from(argc, argv, 2, s);
  s.duration_s = argc > 3 ? std::stod(argv[3]) : 1800.0;
  s.seed = argc > 4 ? std::stoull(argv[4]) : 42;
  const sfdi_test::RunResult r = sfdi_test::run(s);
  const sfdi::OutputVector peak = r.tuner.max_abs().cwiseProduct(s.observer.weights.L);
  std::printf("fault-free %.0f s seed %llu: false alarm %s", s.duration_s,
              static_cast<unsigned long long>(s.seed), r.false_alarm ? "YES" : "no");
  if (r.false_alarm) std::printf(" at %.1f s on channel %d", r.detection_time_s, r.isolated);
  std::printf("\npeak |L_i r_bar_i|:");
  for (int i = 0; i < sfdi::kOutputs; ++i) std::printf(" %.3f", peak[i]);
  std::printf("\n");
  return r.false_alarm ? 1 : 0;
}

int kf_vs_kfi(int argc, char** argv) {
  std::ofstream csv;
  if (argc > 2 && std::string(argv[2]) != "-") {
    csv.open(argv[2]);
    csv << "variant,t_s";
    for (const std::string& c : sfdi::SfdiObserver::channel_names()) csv << ",r_" << c;
    csv << "\n";
  }
  const double scale = argc > 3 ? std::stod(argv[3]) : 1.0;
  std::printf("gain design: default with process noise x %g\n", scale);
  for (sfdi::ObserverVariant v : {sfdi::ObserverVariant::kf, sfdi::ObserverVariant::kfi}) {
    sfdi_test::RunSetup s = sfdi_test::default_setup();
    s.observer.gain = sfdi::default_gain_design(0.1);
    s.observer.gain.process_std *= scale;
    s.observer.variant = v;
    const sfdi_test::CouplingResult c =
        sfdi_test::coupling(s, [&](double t, const sfdi::SfdiObserver::Output& o) {
          if (!csv.is_open()) return;
          csv << (v == sfdi::ObserverVariant::kf ? "KF" : "KFI") << "," << t;
          for (int i = 0; i < sfdi::kOutputs; ++i) csv << "," << o.residual[i];
          csv << "\n";
        });
    std::printf("%s: coupling max(z_q, z_r) / z_p = %.3f, z (rms change per residual) = [",
                v == sfdi::ObserverVariant::kf ? "KF " : "KFI", c.coupling);
    for (int i = 0; i < sfdi::kOutputs; ++i) std::printf(" %.4f", c.z[i]);
    std::printf(" ]\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "table4") return table4(argc, argv);
  if (cmd == "fault-free") return fault_free(argc, argv);
  if (cmd == "kf-vs-kfi") return kf_vs_kfi(argc, argv);
  std::cerr << "usage: sfdi_experiments table4|fault-free|kf-vs-kfi [...]\n";
  return 2;
}
