#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs every Debian 12 package fdisim needs, then the view's page packages from npm
# (app/view/web: uPlot, and playwright-core for the page tests). Idempotent: installs only
# what is missing (and runs apt-get update only then). Needs root for the install; uses sudo
# when not root.
set -euo pipefail

packages=(
  cmake g++ make git pkg-config
  libeigen3-dev            # linear algebra (plant, control, diagnosis)
  libyaml-cpp-dev          # scenario and aircraft files
  libfastrtps-dev          # Fast DDS 2.x
  libssl-dev               # per-launch DDS-Security credentials (CA, certificates, signed documents)
  cyclonedds-dev           # Cyclone DDS 0.10 (examples/cyclone_diagnoser: another vendor joins a run)
  cyclonedds-tools         # its idlc: IDL -> C at build time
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
  iproute2                 # ip netns: the multi-host tests (tests/multihost)
  clang-format             # tools/check-format (./tools/run-tests checks the tree is formatted)
  libcpp-httplib-dev       # `fdisim view`, --view: the live view's HTTP server (docs/VIEW.md)
  chromium                 # the view's page tests, headless (tests/view)
  curl                     # the view's API test (tests/view)
  clang                    # tools/run-fuzzers: the libFuzzer targets (tests/fuzz) need Clang
  libclang-rt-14-dev       # libFuzzer, ASan and UBSan runtimes (-fsanitize=fuzzer); --no-install-recommends skips it
)
# The page's plotting library comes from npm; the machine's Node.js is used when there is one.
if ! command -v npm >/dev/null; then packages+=(nodejs npm); fi

# npm ci into app/view/web/node_modules as package-lock.json pins it (no-op when installed).
install_web() {
  local web
  web="$(cd "$(dirname "$0")/.." && pwd)/app/view/web"
  if [ -f "$web/node_modules/uplot/dist/uPlot.iife.min.js" ] &&
    cmp -s "$web/package-lock.json" "$web/node_modules/.fdisim-installed-lock.json"; then
    echo "setup: the view's npm packages present"
    return
  fi
  echo "setup: npm ci in $web"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$web/package-lock.json" "$web/node_modules/.fdisim-installed-lock.json"
}

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  install_web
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
install_web
echo "setup: done"
