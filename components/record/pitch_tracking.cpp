// SPDX-License-Identifier: MIT
#include "components/record/pitch_tracking.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdisim::record {

PitchTracking::PitchTracking(Params params) : p_(std::move(params)) {
  if (!std::is_sorted(p_.failure_starts_ns.begin(), p_.failure_starts_ns.end())) {
    throw std::invalid_argument("PitchTracking: failure starts must be ascending");
  }
  if (p_.settle_ns < 0) throw std::invalid_argument("PitchTracking: settle_ns must be >= 0");
  if (!(p_.loss_rad > 0.0)) throw std::invalid_argument("PitchTracking: loss_rad must be > 0");
  settled_.resize(p_.failure_starts_ns.size());
}

void PitchTracking::add(std::int64_t t_ns, double pitch_rad) {
  const double e = std::isfinite(pitch_rad) ? std::abs(pitch_rad - p_.reference_rad)
                                            : std::numeric_limits<double>::infinity();
  if (!lost_ns_ && e >= p_.loss_rad) lost_ns_ = t_ns;
  const std::vector<std::int64_t>& starts = p_.failure_starts_ns;
  if (!starts.empty() && t_ns < starts.front()) return;
  ++samples_;
  sum_sq_ += e * e;
  peak_ = std::max(peak_, e);
  // The failure whose window holds t: the last that started at or before t.
  const auto it = std::upper_bound(starts.begin(), starts.end(), t_ns);
  if (it == starts.begin()) return;
  const std::size_t f = static_cast<std::size_t>(it - starts.begin()) - 1;
  if (t_ns - starts[f] < p_.settle_ns) return;
  settled_[f] = std::max(settled_[f].value_or(0.0), e);
}

double PitchTracking::from_s() const {
  return p_.failure_starts_ns.empty() ? 0.0
                                      : static_cast<double>(p_.failure_starts_ns.front()) * 1e-9;
}

double PitchTracking::rms_rad() const {
  return samples_ ? std::sqrt(sum_sq_ / static_cast<double>(samples_)) : 0.0;
}

std::optional<double> PitchTracking::settled_rad() const {
  std::optional<double> worst;
  for (const std::optional<double>& s : settled_) {
    if (s) worst = std::max(worst.value_or(0.0), *s);
  }
  return worst;
}

}  // namespace fdisim::record
