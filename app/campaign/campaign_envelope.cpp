// SPDX-License-Identifier: MIT
#include "app/campaign/campaign_envelope.h"

#include <algorithm>
#include <stdexcept>

#include "app/campaign/diagnoser_model_error.h"
#include "model/aircraft_model.h"
#include "model/trim.h"

namespace fdisim::campaign {
namespace {

using config::MapReader;
using config::Value;

// Trims `aircraft` at every corner of the campaign's trim ranges; the message of the first
// failure names the corner.
void check_trims(const Value& at, const std::string& what, const model::AircraftParams& aircraft,
                 const Campaign& c) {
  const EnvelopeDispersion& e = c.envelope;
  const double speeds[2] = {e.airspeed_mps ? e.airspeed_mps->min : c.base.trim.airspeed_mps,
                            e.airspeed_mps ? e.airspeed_mps->max : c.base.trim.airspeed_mps};
  const double heights[2] = {e.altitude_m ? e.altitude_m->min : c.base.trim.altitude_m,
                             e.altitude_m ? e.altitude_m->max : c.base.trim.altitude_m};
  for (double v : speeds) {
    for (double h : heights) {
      model::TrimRequest request = c.base.trim;
      request.airspeed_mps = v;
      request.altitude_m = h;
      try {
        (void)model::trim_straight_and_level(model::AircraftModel(aircraft), request);
      } catch (const std::exception& ex) {
        at.fail(what + " does not trim at " + config::format_number(v) + " m/s, " +
                config::format_number(h) + " m: " + ex.what());
      }
    }
  }
}

ModelErrorDispersion read_model_error(const Value& v, const Campaign& c) {
  MapReader m = v.as_map();
  ModelErrorDispersion d;
  d.relative = m.required<double>("relative", config::Bounds{0.0, 1.0, false, true});
  const std::vector<std::string>& known = model_error_terms();
  if (const std::optional<Value> terms = m.find("terms")) {
    for (const Value& t : terms->as_sequence()) {
      const std::string name = t.as<std::string>();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        t.fail(
            "expected mass_kg, <C>.<term> (C: CX CY CZ Cl Cm Cn; term: constant, alpha, "
            "alpha2, alpha3, alpha4, beta, abs_beta, p_hat, q_hat, r_hat, p, q, r) or a "
            "surface effect dCX .. dCn, found '" +
            name + "'");
      }
      d.terms.push_back(name);
    }
    if (d.terms.empty()) terms->fail("expected at least one term");
  } else {
    d.terms = known;
  }
  if (const std::optional<Value> names = m.find("diagnosers")) {
    for (const Value& n : names->as_sequence()) {
      const std::string name = n.as_name();
      const bool found =
          std::any_of(c.base.diagnosers.begin(), c.base.diagnosers.end(),
                      [&](const config::DiagnoserSpec& s) { return s.name == name; });
      if (!found) n.fail("no diagnoser '" + name + "' in the base (or the campaign's diagnosers)");
      d.diagnosers.push_back(name);
    }
  } else {
    for (const config::DiagnoserSpec& s : c.base.diagnosers) d.diagnosers.push_back(s.name);
  }
  if (d.diagnosers.empty()) v.fail("the base has no diagnoser to give a model error");
  m.finish();
  return d;
}

}  // namespace

Range read_range(const Value& v, const config::Bounds& bounds) {
  if (v.is_scalar()) {
    const double x = v.as<double>(bounds);
    return {x, x};
  }
  const std::vector<Value> items = v.as_sequence();
  if (items.size() != 2) v.fail("expected a number or a range [min, max]");
  const Range r{items[0].as<double>(bounds), items[1].as<double>(bounds)};
  if (r.max < r.min) v.fail("expected [min, max] with min <= max");
  return r;
}

double shortest_run_s(const Campaign& c) {
  return c.envelope.duration_s ? c.envelope.duration_s->min
                               : static_cast<double>(c.base.duration_ns) * 1e-9;
}

double fault_room_s(const Campaign& c) {
  const int windows = c.envelope.faults_per_run ? c.envelope.faults_per_run->max : 1;
  return shortest_run_s(c) / windows;
}

void read_envelope(MapReader& dispersions, Campaign& c) {
  EnvelopeDispersion& e = c.envelope;
  std::optional<Value> trim_at;
  if (const std::optional<Value> trim = dispersions.find("trim")) {
    trim_at = trim;
    MapReader m = trim->as_map();
    if (const std::optional<Value> v = m.find("airspeed_mps")) {
      e.airspeed_mps = read_range(*v, config::Bounds{0.0, 1000.0, true, false});
    }
    if (const std::optional<Value> h = m.find("altitude_m")) {
      e.altitude_m = read_range(*h, config::in_range(0.0, 20000.0));
    }
    if (!e.airspeed_mps && !e.altitude_m) m.fail("expected airspeed_mps and/or altitude_m");
    m.finish();
    if (c.base.autopilot.reference_given) {
      trim->fail(
          "the base's autopilot has a fixed reference, which a dispersed trim point "
          "would not follow: leave components.autopilot.reference out of the base");
    }
  }
  if (const std::optional<Value> d = dispersions.find("duration_s")) {
    e.duration_s = read_range(*d, config::Bounds{0.0, config::kMaxTime_s, true, false});
    for (const config::GustSpec& g : c.base.wind.gusts) {
      if (static_cast<double>(g.start_ns) * 1e-9 >= e.duration_s->min) {
        d->fail("a gust of the base starts at " + config::format_seconds(g.start_ns) +
                " s, after the shortest run");
      }
    }
  }
  if (const std::optional<Value> n = dispersions.find("faults_per_run")) {
    const std::vector<Value> items = n->is_scalar() ? std::vector<Value>{*n, *n} : n->as_sequence();
    if (items.size() != 2) n->fail("expected a count or a range [min, max]");
    e.faults_per_run = CountRange{items[0].as<int>(config::in_range(1, 100)),
                                  items[1].as<int>(config::in_range(1, 100))};
    if (e.faults_per_run->max < e.faults_per_run->min) n->fail("expected [min, max], min <= max");
  }
  std::optional<Value> model_error_at;
  if (const std::optional<Value> m = dispersions.find("diagnoser_model_error")) {
    model_error_at = m;
    e.model_error = read_model_error(*m, c);
  }

  const Value& at = trim_at ? *trim_at : dispersions.self();
  if (trim_at) check_trims(at, "the base's aircraft", c.base.aircraft, c);
  for (const config::DiagnoserSpec& d : c.base.diagnosers) {
    const model::AircraftParams& own = d.has_aircraft ? d.aircraft : c.base.aircraft;
    if (trim_at && d.has_aircraft) {
      check_trims(*trim_at, "diagnoser '" + d.name + "''s own aircraft", own, c);
    }
    if (!e.model_error) continue;
    const std::vector<std::string>& names = e.model_error->diagnosers;
    if (std::find(names.begin(), names.end(), d.name) == names.end()) continue;
    for (double f : {1.0 - e.model_error->relative, 1.0 + e.model_error->relative}) {
      const model::AircraftParams scaled =
          with_model_error(own, e.model_error->terms, [f] { return f; });
      check_trims(
          *model_error_at,
          "diagnoser '" + d.name + "''s model with every term times " + config::format_number(f),
          scaled, c);
    }
  }
}

}  // namespace fdisim::campaign
