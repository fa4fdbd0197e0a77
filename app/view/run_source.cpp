// SPDX-License-Identifier: MIT
#include "app/view/run_source.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <signal.h>
#include <nlohmann/json.hpp>

#include "components/assembly.h"
#include "components/block_params.h"
#include "config/diagnoser_changes.h"
#include "config/diagnoser_kinds.h"

namespace fdisim::view {
namespace fs = std::filesystem;
using nlohmann::json;

std::string complete_lines(const std::string& text) {
  const std::size_t end = text.rfind('\n');
  return end == std::string::npos ? std::string() : text.substr(0, end + 1);
}

bool servable_name(const std::string& name) {
  if (name.empty() || name.size() > 128 || name.find("..") != std::string::npos) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  auto ends = [&](const std::string& ext) {
    return name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
  };
  return ends(".csv") || ends(".json") || ends(".yaml");
}

namespace {

/// The `<path>.partial-<pid>` of a live process, if there is one.
std::string find_staging(const std::string& path) {
  const fs::path p(path);
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string prefix = p.filename().string() + ".partial-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) == 0) return entry.path().string();
  }
  return {};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> header_of(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> columns;
  if (!std::getline(in, line)) return columns;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) columns.push_back(c);
  return columns;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

RunSource::RunSource(std::string path, std::string staging,
                     std::shared_ptr<const config::Scenario> scenario,
                     std::shared_ptr<LiveStatus> live)
    : path_(std::move(path)),
      staging_(std::move(staging)),
      live_(std::move(live)),
      scenario_(std::move(scenario)),
      scenario_tried_(scenario_ != nullptr) {}

std::string RunSource::directory() const {
  std::error_code ec;
  if (!staging_.empty() && fs::is_directory(staging_, ec)) return staging_;
  if (fs::is_directory(path_, ec)) return path_;
  if (staging_.empty()) return find_staging(path_);
  return {};
}

std::optional<std::string> RunSource::read(const std::string& name, std::uint64_t from,
                                           std::uint64_t max_bytes, std::uint64_t* next) const {
  *next = from;
  const std::string dir = directory();
  if (dir.empty() || !servable_name(name)) return std::nullopt;
  std::ifstream in(dir + "/" + name, std::ios::binary);
  if (!in) return std::nullopt;
  in.seekg(0, std::ios::end);
  const std::uint64_t size = static_cast<std::uint64_t>(in.tellg());
  if (from >= size) return std::string();
  const std::uint64_t n = std::min(size - from, max_bytes);
  std::string text(n, '\0');
  in.seekg(static_cast<std::streamoff>(from));
  in.read(text.data(), static_cast<std::streamsize>(n));
  text.resize(static_cast<std::size_t>(in.gcount()));
  text = complete_lines(text);
  *next = from + text.size();
  return text;
}

std::shared_ptr<const config::Scenario> RunSource::scenario() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (scenario_tried_) return scenario_;
  const std::string dir = directory();
  if (dir.empty()) return nullptr;
  const std::string file = dir + "/scenario.yaml";
  std::error_code ec;
  if (!fs::exists(file, ec)) return nullptr;  // written at the end: try again later
  scenario_tried_ = true;
  try {
    scenario_ = std::make_shared<const config::Scenario>(config::load_scenario(file));
  } catch (const std::exception&) {
    scenario_ = nullptr;  // a run of another version: the files' headers still serve
  }
  return scenario_;
}

std::string RunSource::meta_json() const {
  const std::string dir = directory();
  json m;
  m["path"] = path_;
  m["directory"] = dir;
  json files = json::object();
  std::error_code ec;
  if (!dir.empty()) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file(ec) && servable_name(name)) files[name] = entry.file_size(ec);
    }
  }
  m["files"] = files;
  const auto s = scenario();
  m["has_scenario"] = s != nullptr;
  json surfaces = json::array();
  json diagnosers = json::array();
  if (s) {
    m["name"] = s->name;
    m["dt_ns"] = s->dt_ns;
    m["total_steps"] = s->steps();
    m["reference"] = {{"altitude_m", s->autopilot.reference.altitude_m},
                      {"airspeed_mps", s->autopilot.reference.airspeed_mps},
                      {"heading_rad", s->autopilot.reference.heading_rad}};
    for (const auto& surface : s->aircraft.surfaces) surfaces.push_back(surface.name);
    json faults = json::array();
    for (const auto& f : s->faults) {
      faults.push_back(
          {{"target", f.is_sensor_fault() ? f.sensor : f.surface},
           {"kind", f.kind_name()},
           {"start_s", static_cast<double>(f.start_ns) / 1e9},
           {"end_s", f.end_ns == config::kNever ? json(nullptr)
                                                : json(static_cast<double>(f.end_ns) / 1e9)}});
    }
    m["faults"] = faults;
    const model::TrimPoint trim = setup::trim_for(*s);
    for (const auto& d : s->diagnosers) {
      json entry{{"name", d.name}, {"kind", d.kind}};
      try {
        const diagnosis::DiagnoserNames names = config::diagnoser_names(*s, d, trim);
        entry["targets"] = names.targets;
      } catch (const std::exception&) {
        entry["targets"] = json::array();
      }
      json plots = json::array();
      if (const config::DiagnoserKind* kind = config::find_diagnoser_kind(d.kind)) {
        for (const auto& p : kind->plots) {
          plots.push_back({{"ylabel", p.ylabel}, {"signals", p.signals}, {"scale", p.scale}});
        }
      }
      entry["plots"] = plots;
      diagnosers.push_back(entry);
    }
    json changes = json::array();
    const runtime::Membership membership = config::membership_of(*s);
    for (const auto& c : membership.changes()) {
      changes.push_back({{"step", c.step},
                         {"t_s", static_cast<double>(c.step * s->dt_ns) / 1e9},
                         {"action", runtime::action_name(c.action)},
                         {"diagnoser", c.name}});
    }
    m["membership_changes"] = changes;
    m["components"] = assembly::component_names(*s);
  } else {
    // No scenario (yet): what the CSV headers say.
    m["name"] = fs::path(path_).filename().string();
    if (!dir.empty()) {
      for (const std::string& c : header_of(dir + "/surface_deflections.csv")) {
        if (c.size() > 4 && c.compare(c.size() - 4, 4, "_rad") == 0)
          surfaces.push_back(c.substr(0, c.size() - 4));
      }
      for (const auto& [name, size] : files.items()) {
        if (name.rfind("diagnosis_", 0) == 0 && name.size() > 14) {
          diagnosers.push_back({{"name", name.substr(10, name.size() - 14)},
                                {"kind", ""},
                                {"targets", json::array()},
                                {"plots", json::array()}});
        }
      }
    }
  }
  m["surfaces"] = surfaces;
  m["diagnosers"] = diagnosers;
  if (!dir.empty() && fs::exists(dir + "/summary.json", ec)) {
    try {
      m["summary"] = json::parse(read_text(dir + "/summary.json"));
    } catch (const json::exception&) {
      // being written: the next call sees it whole
    }
  }
  return m.dump();
}

std::int64_t RunSource::last_recorded_step(const std::string& dir) const {
  std::ifstream in(dir + "/aircraft_state.csv", std::ios::binary);
  if (!in) return -1;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
  std::string tail(static_cast<std::size_t>(size - from), '\0');
  in.seekg(from);
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  tail = complete_lines(tail);
  if (tail.size() < 2) return -1;
  const std::size_t start = tail.rfind('\n', tail.size() - 2);
  const std::string line = tail.substr(start == std::string::npos ? 0 : start + 1);
  const std::size_t comma = line.find(',');
  if (comma == std::string::npos || line.compare(0, 3, "t_s") == 0) return -1;
  return std::strtoll(line.c_str() + comma + 1, nullptr, 10);
}

std::string RunSource::status_json() {
  const std::string dir = directory();
  const auto s = scenario();
  json st;
  std::error_code ec;
  std::string state = dir.empty() ? "waiting" : "running";
  json summary;
  if (!dir.empty() && fs::exists(dir + "/summary.json", ec)) {
    try {
      summary = json::parse(read_text(dir + "/summary.json"));
      state = summary.value("verdict", std::string("finished"));
      if (state == "ok") state = "finished";
    } catch (const json::exception&) {
    }
  } else if (!live_ && dir == path_) {
    state = "incomplete";  // a final directory without summary: not a run we can follow
  }
  if (live_ && live_->state.load() == 1 && state == "running") state = "finishing";
  const std::int64_t recorded = dir.empty() ? -1 : last_recorded_step(dir);
  const std::int64_t complete = live_ ? live_->complete_step.load() : -1;
  const std::int64_t step = std::max(recorded, complete);
  const std::int64_t dt_ns = s ? s->dt_ns : 0;
  const double wall_s = live_ ? seconds_since(live_->started) : seconds_since(created_);
  st["state"] = state;
  st["recorded_step"] = recorded;
  st["complete_step"] = complete;
  st["step"] = step;
  st["wall_s"] = wall_s;
  if (s) {
    st["total_steps"] = s->steps();
    st["t_s"] = static_cast<double>(std::max<std::int64_t>(step, 0) * dt_ns) / 1e9;
  }
  {
    // The rate the steps move at, over the last 3 s the viewer watched.
    std::lock_guard<std::mutex> lock(mutex_);
    samples_.push_back({wall_s, step});
    while (samples_.size() > 2 && samples_.front().wall_s < wall_s - 3.0) {
      samples_.erase(samples_.begin());
    }
    const Sample& first = samples_.front();
    if (dt_ns > 0 && wall_s - first.wall_s > 0.2 && state == "running") {
      st["rtf_recent"] =
          static_cast<double>((step - first.step) * dt_ns) * 1e-9 / (wall_s - first.wall_s);
    }
  }
  if (summary.contains("real_time_factor")) {
    st["rtf_overall"] = summary["real_time_factor"];
  } else if (live_ && dt_ns > 0 && wall_s > 0 && step >= 0) {
    st["rtf_overall"] = static_cast<double>(step * dt_ns) * 1e-9 / wall_s;
  }
  if (live_) st["mode"] = live_->mode;
  if (s) {
    const runtime::Membership membership = config::membership_of(*s);
    const std::int64_t k = std::max<std::int64_t>(step, 0);
    json members = json::array();
    for (const std::string& name : assembly::component_names(*s)) {
      if (!membership.defines(name) || membership.present(name, k)) members.push_back(name);
    }
    st["members"] = members;
    st["active"] = membership.active_at(k);
  }
  return st.dump();
}

}  // namespace fdisim::view
