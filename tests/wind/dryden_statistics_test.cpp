// SPDX-License-Identifier: MIT
// Statistics of the generated Dryden turbulence against MIL-F-8785C's analytic spectra.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "model/wind_model.h"
#include "numerics/units.h"

using namespace fdisim::model;
using namespace fdisim::numerics;

namespace {

using fdisim::numerics::kPi;

// The record. Straight flight at 25 m/s with explicit intensities, 50 Hz.
// Record length: for a process with correlation time tau the mean-square estimate over T
// has a relative standard deviation sqrt(2 tau' / T), tau' = int rho^2 (tau' = tau for the
// first-order u, 5/8 tau for v, w). With tau_u = L_u / V = 4 s and T = 2e5 s that is 0.63 %
// for u (0.35 % for v, 0.25 % for w), so the 3 % tolerance below is about 5 sigma.
constexpr double kAirspeed_mps = 25.0;
constexpr std::int64_t kDt_ns = 20'000'000;
constexpr double kFs_Hz = 1e9 / kDt_ns;
constexpr std::int64_t kSteps = 10'000'000;  // 2e5 s
const Eigen::Vector3d kSigma_mps(1.5, 1.2, 0.9);
const Eigen::Vector3d kScale_m(100.0, 100.0, 50.0);
constexpr double kWingspan_m = 2.0;

// Welch: Hann window, N = 8192 (164 s, 0.0061 Hz bins), 50 % overlap, ~2440 segments. Per
// averaged bin the relative standard deviation is about sqrt(1.33 / 2440) = 2.3 %, so the
// 10 % tolerance is over 4 sigma. The lowest bin is 8 bins up so that the window's
// smoothing of the spectrum's curvature stays near 1 %.
constexpr int kSegment = 8192;
constexpr std::array<int, 6> kBins = {8, 20, 50, 130, 330, 820};  // 0.049 .. 5.0 Hz

struct Record {
  Eigen::Vector3d mean_square_mps2 = Eigen::Vector3d::Zero();  // u, v, w
  Eigen::Vector3d rate_mean_square = Eigen::Vector3d::Zero();  // p, q, r
  std::array<std::array<double, kBins.size()>, 3> psd{};       // one-sided [m^2/s^2/Hz]
  int segments = 0;
};

void accumulate_segment(const std::array<std::vector<double>, 3>& buf,
                        const std::vector<double>& window, Record& r) {
  // Goertzel at each bin, all bins in one pass so their recurrences run side by side.
  for (int c = 0; c < 3; ++c) {
    std::array<double, kBins.size()> s1{}, s2{}, coef{};
    for (std::size_t b = 0; b < kBins.size(); ++b)
      coef[b] = 2.0 * std::cos(2.0 * kPi * kBins[b] / kSegment);
    for (int n = 0; n < kSegment; ++n) {
      const double x = buf[c][n] * window[n];
      for (std::size_t b = 0; b < kBins.size(); ++b) {
        const double s = x + coef[b] * s1[b] - s2[b];
        s2[b] = s1[b];
        s1[b] = s;
      }
    }
    for (std::size_t b = 0; b < kBins.size(); ++b)
      r.psd[c][b] += s1[b] * s1[b] + s2[b] * s2[b] - coef[b] * s1[b] * s2[b];
  }
  ++r.segments;
}

const Record& long_record() {
  static const Record record = [] {
    WindParams p;
    p.dt_ns = kDt_ns;
    p.seed = 20240611;
    p.dryden.enabled = true;
    p.dryden.explicit_intensity = true;
    p.dryden.sigma_mps = kSigma_mps;
    p.dryden.scale_length_m = kScale_m;
    p.dryden.wingspan_m = kWingspan_m;
    WindModel wind(p);

    std::vector<double> window(kSegment);
    double w2 = 0.0;
    for (int n = 0; n < kSegment; ++n) {
      window[n] = 0.5 * (1.0 - std::cos(2.0 * kPi * n / kSegment));
      w2 += window[n] * window[n];
    }
    std::array<std::vector<double>, 3> buf;
    for (auto& b : buf) b.assign(kSegment, 0.0);

    Record r;
    int fill = 0;
    const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (std::int64_t k = 0; k < kSteps; ++k) {
      const WindSample& s = wind.step(k, 100.0, kAirspeed_mps, q);
      r.mean_square_mps2 += s.linear_turbulence_B_mps.cwiseAbs2();
      r.rate_mean_square += s.turbulence_rates_B_radps.cwiseAbs2();
      for (int c = 0; c < 3; ++c) buf[c][fill] = s.linear_turbulence_B_mps[c];
      if (++fill == kSegment) {
        accumulate_segment(buf, window, r);
        for (auto& b : buf) std::copy(b.begin() + kSegment / 2, b.end(), b.begin());
        fill = kSegment / 2;
      }
    }
    r.mean_square_mps2 /= static_cast<double>(kSteps);
    r.rate_mean_square /= static_cast<double>(kSteps);
    // One-sided density: 2 |X|^2 / (fs sum w^2), averaged over segments.
    for (auto& c : r.psd)
      for (auto& v : c) v *= 2.0 / (kFs_Hz * w2 * r.segments);
    return r;
  }();
  return record;
}

// MIL-F-8785C Phi(omega) with int_0^inf Phi d omega = sigma^2 [m^2/s^2 / (rad/s)].
double phi_u(double omega, double sigma, double L, double V) {
  const double a = L * omega / V;
  return sigma * sigma * 2.0 * L / (kPi * V) / (1.0 + a * a);
}
double phi_vw(double omega, double sigma, double L, double V) {
  const double a2 = (L * omega / V) * (L * omega / V);
  return sigma * sigma * L / (kPi * V) * (1.0 + 3.0 * a2) / ((1.0 + a2) * (1.0 + a2));
}

// The sampled process (exact discretisation) has the continuous spectrum folded at Nyquist:
// G_s(f) = sum_m G(|f + m fs|), with G(f) = 2 pi Phi(2 pi f) one-sided in Hz.
template <class Phi>
double sampled_psd(Phi phi, double f) {
  double g = 0.0;
  for (int m = -400; m <= 400; ++m) g += 2.0 * kPi * phi(2.0 * kPi * std::abs(f + m * kFs_Hz));
  return g;
}

// int_0^inf g(omega) d omega: omega = c t / (1 - t), Simpson's rule on t in [0, 1].
template <class G>
double integrate(G g, double c) {
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    // The integrands fall as omega^-2, so g jac has a finite limit at t = 1: take it just short.
    const double t = (i == n) ? 1.0 - 1e-12 : static_cast<double>(i) / n;
    const double omega = c * t / (1.0 - t);
    const double jac = c / ((1.0 - t) * (1.0 - t));
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += w * g(omega) * jac;
  }
  return sum / (3.0 * n);
}

}  // namespace

SCENARIO("Dryden turbulence has the specified intensities and the Dryden spectrum",
         "[wind][dryden][statistics]") {
  GIVEN("2e5 s of turbulence at 25 m/s, sigma = (1.5, 1.2, 0.9) m/s, L = (100, 100, 50) m") {
    const Record& r = long_record();
    THEN("the mean squares of u_g, v_g, w_g are sigma^2 within 3 %") {
      for (int c = 0; c < 3; ++c) {
        INFO("axis " << c << ": measured " << r.mean_square_mps2[c] << " expected "
                     << kSigma_mps[c] * kSigma_mps[c]);
        CHECK(r.mean_square_mps2[c] == Approx(kSigma_mps[c] * kSigma_mps[c]).epsilon(0.03));
      }
    }
    THEN("the mean square of p_g is sigma_p^2 from the MIL-F-8785C Phi_p within 3 %") {
      WindParams p;
      p.dryden.explicit_intensity = true;
      p.dryden.sigma_mps = kSigma_mps;
      p.dryden.scale_length_m = kScale_m;
      p.dryden.wingspan_m = kWingspan_m;
      const double sigma_p = WindModel(p).intensity(100.0).sigma_p_radps;
      // Cross-check sigma_p against the numerical integral of Phi_p.
      const double b = kWingspan_m, V = kAirspeed_mps, Lw = kScale_m.z(), sw = kSigma_mps.z();
      const double var_p = integrate(
          [&](double om) {
            const double a = 4.0 * b * om / (kPi * V);
            return sw * sw / (V * Lw) * 0.8 * std::cbrt(kPi * Lw / (4.0 * b)) / (1.0 + a * a);
          },
          kPi * V / (4.0 * b));
      CHECK(sigma_p * sigma_p == Approx(var_p).epsilon(1e-6));
      INFO("measured " << r.rate_mean_square.x() << " expected " << var_p);
      CHECK(r.rate_mean_square.x() == Approx(var_p).epsilon(0.03));
    }
    THEN("the mean squares of q_g and r_g match the integrals of Phi_q, Phi_r within 5 %") {
      // Phi_q = (omega/V)^2 / (1 + (4b omega / pi V)^2) Phi_w, Phi_r likewise with 3b and
      // Phi_v (MIL-F-8785C). The lagged derivative holds y linear between samples, a small
      // approximation at 50 Hz (docs/WIND.md), hence the wider tolerance.
      const double b = kWingspan_m, V = kAirspeed_mps;
      const double var_q = integrate(
          [&](double om) {
            const double a = 4.0 * b * om / (kPi * V);
            return (om / V) * (om / V) / (1.0 + a * a) *
                   phi_vw(om, kSigma_mps.z(), kScale_m.z(), V);
          },
          V / kScale_m.z());
      const double var_r = integrate(
          [&](double om) {
            const double a = 3.0 * b * om / (kPi * V);
            return (om / V) * (om / V) / (1.0 + a * a) *
                   phi_vw(om, kSigma_mps.y(), kScale_m.y(), V);
          },
          V / kScale_m.y());
      INFO("q: measured " << r.rate_mean_square.y() << " expected " << var_q);
      INFO("r: measured " << r.rate_mean_square.z() << " expected " << var_r);
      CHECK(r.rate_mean_square.y() == Approx(var_q).epsilon(0.05));
      CHECK(r.rate_mean_square.z() == Approx(var_r).epsilon(0.05));
    }
  }
  // One scenario for both, so that ctest (one process per test case) builds the record once.
  GIVEN("the Welch estimate of the same record at bins from 0.05 to 5 Hz") {
    const Record& r = long_record();
    THEN("each averaged bin is within 10 % of the analytic Dryden PSD (folded at Nyquist)") {
      const double V = kAirspeed_mps;
      for (std::size_t b = 0; b < kBins.size(); ++b) {
        const double f = kBins[b] * kFs_Hz / kSegment;
        const double gu =
            sampled_psd([&](double om) { return phi_u(om, kSigma_mps.x(), kScale_m.x(), V); }, f);
        const double gv =
            sampled_psd([&](double om) { return phi_vw(om, kSigma_mps.y(), kScale_m.y(), V); }, f);
        const double gw =
            sampled_psd([&](double om) { return phi_vw(om, kSigma_mps.z(), kScale_m.z(), V); }, f);
        INFO("f = " << f << " Hz: u " << r.psd[0][b] / gu << ", v " << r.psd[1][b] / gv << ", w "
                    << r.psd[2][b] / gw << " (measured / analytic)");
        CHECK(r.psd[0][b] == Approx(gu).epsilon(0.10));
        CHECK(r.psd[1][b] == Approx(gv).epsilon(0.10));
        CHECK(r.psd[2][b] == Approx(gw).epsilon(0.10));
      }
    }
  }
}
