// SPDX-License-Identifier: MIT
#include "tests/fuzz/fuzz_support.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace fdisim::fuzz {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir;
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "fdisim-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("fuzz: mkdtemp failed");
    dir = pattern;
    const fs::path deploy = fs::path(FDISIM_SOURCE_DIR) / "deploy";
    for (const char* sub : {"aircraft", "scenarios", "sfdi"}) {
      fs::create_directory_symlink(deploy / sub, dir / sub);
    }
    fs::create_directory(dir / "campaigns");
    for (const auto& entry : fs::directory_iterator(deploy / "campaigns")) {
      fs::create_symlink(entry.path(), dir / "campaigns" / entry.path().filename());
    }
  }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);  // removes the links, never what they point to
  }
};

}  // namespace

const std::string& scratch_dir() {
  static const Scratch scratch;
  static const std::string path = scratch.dir.string();
  return path;
}

std::string write_scratch(const std::string& relative, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch_dir() + "/" + relative;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("fuzz: cannot write " + path);
  return path;
}

}  // namespace fdisim::fuzz
