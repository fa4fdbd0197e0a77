// SPDX-License-Identifier: MIT
#include "app/view/run_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "app/view/view_server.h"

namespace fdisim::view {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

/// A number to 5 significant digits (shorter text; the page draws, it does not compute).
std::string short_number(const std::string& field) {
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  if (end == field.c_str() || *end != '\0' || !std::isfinite(v)) return field;
  if (v == std::floor(v) && std::fabs(v) < 1e9) return field;  // integers as they are
  char text[32];
  std::snprintf(text, sizeof text, "%.5g", v);
  return text;
}

/// Text safe inside <script>: no "</" that could close the element.
std::string script_safe(std::string text) {
  for (std::size_t at = 0; (at = text.find("</", at)) != std::string::npos; at += 3) {
    text.replace(at, 2, "<\\/");
  }
  return text;
}

}  // namespace

bool is_discrete_column(const std::string& c) {
  static const std::set<std::string> names{"fault_detected", "isolated", "under_test",
                                           "truth_target", "active_faults"};
  return names.count(c) > 0 || (c.size() > 7 && c.compare(c.size() - 7, 7, "_faulty") == 0);
}

std::string decimate_csv(const std::string& csv, std::size_t max_rows,
                         const std::function<bool(const std::string&)>& keep) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line)) return {};
  const std::vector<std::string> header = split(line);
  std::vector<std::size_t> kept, discrete;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i < 2 || keep(header[i])) {
      kept.push_back(i);
      if (is_discrete_column(header[i])) discrete.push_back(i);
    }
  }
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (!line.empty()) rows.push_back(split(line));
  }
  const std::size_t stride = rows.size() <= max_rows ? 1 : (rows.size() + max_rows - 1) / max_rows;
  auto field = [](const std::vector<std::string>& row, std::size_t i) -> const std::string& {
    static const std::string empty;
    return i < row.size() ? row[i] : empty;
  };
  std::string out;
  for (std::size_t j = 0; j < kept.size(); ++j) out += (j ? "," : "") + header[kept[j]];
  out += '\n';
  auto emit = [&](const std::vector<std::string>& row) {
    for (std::size_t j = 0; j < kept.size(); ++j) {
      out += (j ? "," : "") + short_number(field(row, kept[j]));
    }
    out += '\n';
  };
  std::size_t emitted_at = SIZE_MAX;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    bool changes = false;
    if (r > 0) {
      for (std::size_t i : discrete) changes |= field(rows[r], i) != field(rows[r - 1], i);
    }
    const bool last = r + 1 == rows.size();
    if (r % stride == 0 || changes || last) {
      // The row before an edge too, so that a step drawn from the kept rows is where it was.
      if (changes && emitted_at != r - 1) emit(rows[r - 1]);
      emit(rows[r]);
      emitted_at = r;
    }
  }
  return out;
}

std::string report_html(const std::string& dir) {
  if (!fs::exists(fs::path(dir) / "aircraft_state.csv")) {
    throw std::runtime_error(dir + ": no aircraft_state.csv (not a recorded run directory)");
  }
  RunSource source(dir);
  json meta = json::parse(source.meta_json());
  meta.erase("path");  // the folder it was written in (a staging one): of no use elsewhere
  meta.erase("directory");
  json files = json::object();
  static const std::set<std::string> state_columns{"altitude_m", "airspeed_mps", "roll_rad",
                                                   "pitch_rad",  "yaw_rad",      "p_radps",
                                                   "q_radps",    "r_radps"};
  auto add = [&](const std::string& name, const std::function<bool(const std::string&)>& keep) {
    const fs::path path = fs::path(dir) / name;
    if (fs::exists(path)) files[name] = decimate_csv(read_text(path), kReportRows, keep);
  };
  add("aircraft_state.csv", [](const std::string& c) { return state_columns.count(c) > 0; });
  add("actuator_commands.csv", [](const std::string&) { return true; });
  add("surface_deflections.csv", [](const std::string&) { return true; });
  add("fault_truth.csv", [](const std::string& c) { return is_discrete_column(c); });
  for (const json& d : meta["diagnosers"]) {
    const std::string name = "diagnosis_" + d["name"].get<std::string>() + ".csv";
    std::set<std::string> signals;
    for (const json& p : d["plots"]) {
      for (const json& s : p["signals"]) signals.insert(s.get<std::string>());
    }
    int index = 0;  // without the kind's plots the page draws the first 4 signals
    add(name, [&signals, &index](const std::string& c) {
      ++index;
      return is_discrete_column(c) || signals.count(c) > 0 || (signals.empty() && index <= 8);
    });
  }
  json report{{"runs", json::array({{{"meta", meta}, {"files", files}}})}};
  const fs::path web(web_dir());
  std::string page = read_text(web / "index.html");
  auto inline_tag = [&](const std::string& tag, const std::string& replacement) {
    const std::size_t at = page.find(tag);
    if (at == std::string::npos) throw std::runtime_error("index.html: no " + tag);
    page.replace(at, tag.size(), replacement);
  };
  inline_tag("<link rel=\"stylesheet\" href=\"uplot.css\">",
             "<style>" + read_text(web / "node_modules/uplot/dist/uPlot.min.css") + "</style>");
  inline_tag("<link rel=\"stylesheet\" href=\"view.css\">",
             "<style>" + read_text(web / "view.css") + "</style>");
  inline_tag(
      "<script src=\"uplot.js\"></script>",
      "<script>" + script_safe(read_text(web / "node_modules/uplot/dist/uPlot.iife.min.js")) +
          "</script>\n<script>window.FDISIM_REPORT = " + script_safe(report.dump()) + ";</script>");
  inline_tag("<script src=\"view.js\"></script>",
             "<script>" + script_safe(read_text(web / "view.js")) + "</script>");
  return page;
}

std::string write_report(const std::string& dir, const std::string& out) {
  const std::string path = out.empty() ? dir + "/report.html" : out;
  const std::string html = report_html(dir);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary);
    f << html;
    f.close();
    if (!f) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": write failed");
    }
  }
  fs::rename(tmp, path);
  return path;
}

std::string write_report_of_run(const std::string& dir) noexcept {
  try {
    if (!fs::exists(fs::path(dir) / "aircraft_state.csv")) return {};
    write_report(dir);
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace fdisim::view
