#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian 12 package fdisim needs. Idempotent: installs only what is missing
# (and runs apt-get update only then). Needs root for the install; uses sudo when not root.
set -euo pipefail

packages=(
  cmake g++ make git pkg-config
  libeigen3-dev            # linear algebra (plant, control, diagnosis)
  libyaml-cpp-dev          # scenario and aircraft files
  libfastrtps-dev          # Fast DDS 2.x
  fastddsgen               # IDL -> C++ at build time
  fastdds-tools            # `fastdds` CLI: discovery server, shm clean
  default-jre-headless     # fastddsgen is a Java program
  catch2                   # Catch2 v2 unit tests
  libcli11-dev             # command-line parsing (subcommands, --help)
  nlohmann-json3-dev       # manifest.json / summary.json
  gnuplot-nox              # `fdisim plot`: PNG figures drawn from the run's CSVs
  libsqlite3-dev           # `fdisim campaign`: the results database (docs/CAMPAIGNS.md)
  sqlite3                  # querying campaign databases by hand (docs/CAMPAIGNS.md)
  python3                  # tools/check-fingerprints (the scenario_fingerprints test)
  clang-format             # tools/check-format (./tools/run-tests checks the tree is formatted)
  clang                    # tools/run-fuzzers: the libFuzzer targets (tests/fuzz) need Clang
  libclang-rt-14-dev       # libFuzzer, ASan and UBSan runtimes (-fsanitize=fuzzer); --no-install-recommends skips it
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
as_root=()
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
# --no-install-recommends: libasio-dev would otherwise pull ~150 MiB of Boost nobody needs.
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
