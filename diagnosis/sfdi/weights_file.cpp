// SPDX-License-Identifier: MIT
#include "diagnosis/sfdi/weights_file.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "model/linearize.h"

namespace fdisim::diagnosis::sfdi {
namespace {

std::string channel_name(int i) {
  return model::name_of(model::sfdi_outputs()[static_cast<std::size_t>(i)]);
}

[[noreturn]] void bad(int line, const std::string& what) {
  throw std::runtime_error("sfdi weights: line " + std::to_string(line) + ": " + what);
}

}  // namespace

void write_weights(std::ostream& out, const SfdiWeights& w, const std::string& comment) {
  if (!comment.empty()) {
    std::istringstream lines(comment);
    std::string l;
    while (std::getline(lines, l)) out << "# " << l << "\n";
  }
  out << "sfdi-weights 1\n";
  for (int i = 0; i < kOutputs; ++i) {
    out << channel_name(i) << " " << std::setprecision(17) << w.L[i] << "\n";
  }
}

SfdiWeights read_weights(std::istream& in) {
  SfdiWeights w;
  std::string line;
  int line_no = 0, channel = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string key, extra;
    double value = 0.0;
    if (!(s >> key >> value) || (s >> extra)) bad(line_no, "expected '<name> <number>'");
    if (channel < 0) {
      if (key != "sfdi-weights" || value != 1.0) bad(line_no, "expected header 'sfdi-weights 1'");
      channel = 0;
      continue;
    }
    if (channel >= kOutputs) bad(line_no, "more than " + std::to_string(kOutputs) + " channels");
    if (key != channel_name(channel)) {
      bad(line_no, "expected channel '" + channel_name(channel) + "', found '" + key + "'");
    }
    if (!(value > 0.0) || !std::isfinite(value)) bad(line_no, "weight must be > 0 and finite");
    w.L[channel++] = value;
  }
  if (channel != kOutputs) {
    bad(line_no, "expected " + std::to_string(kOutputs) + " channels, found " +
                     std::to_string(channel < 0 ? 0 : channel));
  }
  return w;
}

void write_weights_file(const std::string& path, const SfdiWeights& w, const std::string& comment) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("sfdi weights: cannot write " + path);
  write_weights(f, w, comment);
  if (!f) throw std::runtime_error("sfdi weights: write failed on " + path);
}

SfdiWeights read_weights_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("sfdi weights: cannot read " + path);
  return read_weights(f);
}

}  // namespace fdisim::diagnosis::sfdi
