// SPDX-License-Identifier: MIT
#include "dds/transport_options.h"

#include <arpa/inet.h>
#include <cstdlib>
#include <stdexcept>

namespace fdisim::dds {

namespace {

bool is_ipv4(const std::string& text) {
  in_addr a{};
  return ::inet_pton(AF_INET, text.c_str(), &a) == 1;
}

std::string from_env(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? "" : v;
}

}  // namespace

void add_transport_options(CLI::App& app, TransportArgs& args) {
  app.add_option("--transport", args.transport,
                 "localhost (default), shm, udp (127.0.0.1 only), lab (several hosts: UDP on "
                 "--address) or profile (FASTRTPS_DEFAULT_PROFILES_FILE)");
  app.add_option("--address", args.address,
                 "lab: this host's IPv4 address on the lab network (default: $FDISIM_ADDRESS)");
  app.add_option("--discovery-server", args.discovery_server,
                 "lab: ADDRESS[:PORT] of a `fastdds discovery -i 0` server instead of multicast "
                 "discovery (default: $FDISIM_DISCOVERY_SERVER)");
}

void apply_transport_options(const TransportArgs& args, RunChannel& run) {
  run.transport = parse_transport(args.transport);
  run.address = args.address.empty() ? from_env("FDISIM_ADDRESS") : args.address;
  run.discovery_server =
      args.discovery_server.empty() ? from_env("FDISIM_DISCOVERY_SERVER") : args.discovery_server;
  if (run.transport != Transport::lab) {
    if (!args.address.empty() || !args.discovery_server.empty()) {
      throw std::invalid_argument("--address and --discovery-server go with --transport lab");
    }
    run.address.clear();
    run.discovery_server.clear();
    return;
  }
  if (run.address.empty()) {
    throw std::invalid_argument(
        "--transport lab needs --address (or FDISIM_ADDRESS): this "
        "host's IPv4 address on the lab network");
  }
  if (!is_ipv4(run.address)) {
    throw std::invalid_argument("--address '" + run.address + "': expected an IPv4 address");
  }
  if (!run.discovery_server.empty()) {
    const auto colon = run.discovery_server.rfind(':');
    const std::string host = run.discovery_server.substr(0, colon);
    const std::string port =
        colon == std::string::npos ? "11811" : run.discovery_server.substr(colon + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (!is_ipv4(host) || port.empty() || *end != '\0' || p < 1 || p > 65535) {
      throw std::invalid_argument("--discovery-server '" + run.discovery_server +
                                  "': expected IPV4ADDRESS[:PORT]");
    }
  }
}

std::vector<std::string> transport_arguments(const RunChannel& run) {
  std::vector<std::string> a{"--transport", to_string(run.transport)};
  if (run.transport == Transport::lab) {
    a.insert(a.end(), {"--address", run.address});
    if (!run.discovery_server.empty())
      a.insert(a.end(), {"--discovery-server", run.discovery_server});
  }
  return a;
}

}  // namespace fdisim::dds
