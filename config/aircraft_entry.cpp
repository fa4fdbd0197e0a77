// SPDX-License-Identifier: MIT
#include "config/aircraft_entry.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "config/config_error.h"
#include "model/surface_vector.h"

namespace fdisim::config::detail {
namespace {

std::string surface_list(const model::AircraftParams& a) {
  std::string text;
  for (const model::SurfaceParams& p : a.surfaces) {
    text += (text.empty() ? "" : ", ") + p.name + " (" + p.group + ")";
  }
  return text;
}

}  // namespace

model::AircraftParams read_aircraft_entry(const Value& v, std::string& path) {
  if (v.is_map()) {
    path = v.file();  // inlined: it came from this file
    return read_aircraft(v);
  }
  if (!v.is_scalar()) v.fail("expected the path of an aircraft file or an aircraft map");
  path = (std::filesystem::path(v.file()).parent_path() / v.as<std::string>())
             .lexically_normal()
             .string();
  // Checked and opened here so that a wrong path is reported at the line that names it (a FIFO
  // is refused before it is opened: opening one would block).
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) {  // a missing file is said below, with errno
    try {
      check_config_file(path);
    } catch (const ConfigError& e) {
      v.fail("aircraft file '" + path + "': " + e.message());
    }
  }
  if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
    std::fclose(file);
  } else {
    v.fail("cannot open aircraft file '" + path +
           "' (named relative to the folder of the file that names it): " + std::strerror(errno));
  }
  return load_aircraft(path);
}

model::AircraftParams with_surface_clones(model::AircraftParams aircraft,
                                          const std::vector<SurfaceCloneSpec>& clones) {
  for (const SurfaceCloneSpec& c : clones) {
    for (const model::SurfaceParams& p : aircraft.surfaces) {
      if (p.name == c.clone_of) {
        aircraft.surfaces.push_back(model::cloned_surface(p, c.name, c.efficiency));
        break;
      }
    }
  }
  return aircraft;
}

void check_same_surfaces(const Value& where, const model::AircraftParams& own,
                         const model::AircraftParams& truth) {
  bool same = own.surfaces.size() == truth.surfaces.size();
  for (std::size_t i = 0; same && i < own.surfaces.size(); ++i) {
    same = own.surfaces[i].name == truth.surfaces[i].name &&
           own.surfaces[i].group == truth.surfaces[i].group;
  }
  if (!same) {
    where.fail("the diagnoser's aircraft must have the scenario aircraft's surfaces, in its order" +
               std::string(" (after the scenario's surfaces: clones): expected ") +
               surface_list(truth) + "; found " + surface_list(own));
  }
}

}  // namespace fdisim::config::detail
