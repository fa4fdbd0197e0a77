// SPDX-License-Identifier: MIT
// The transport options of every run process (dds/transport_options.h): --transport lab takes
// this host's address from --address or FDISIM_ADDRESS, bad values are refused by name, and the
// launch hands its children exactly the options it was given.
#include <catch2/catch.hpp>

#include <cstdlib>

#include "dds/transport_options.h"

using namespace fdisim::dds;

namespace {

RunChannel applied(const TransportArgs& args) {
  RunChannel run;
  apply_transport_options(args, run);
  return run;
}

}  // namespace

TEST_CASE("transport lab takes the address from --address, else from FDISIM_ADDRESS") {
  ::unsetenv("FDISIM_ADDRESS");
  ::unsetenv("FDISIM_DISCOVERY_SERVER");
  CHECK_THROWS_WITH(applied({"lab", "", ""}), Catch::Contains("--transport lab needs --address"));
  CHECK(applied({"lab", "10.1.2.3", ""}).address == "10.1.2.3");
  ::setenv("FDISIM_ADDRESS", "10.9.9.9", 1);
  ::setenv("FDISIM_DISCOVERY_SERVER", "10.9.9.1:11811", 1);
  const RunChannel from_env = applied({"lab", "", ""});
  CHECK(from_env.address == "10.9.9.9");
  CHECK(from_env.discovery_server == "10.9.9.1:11811");
  CHECK(applied({"lab", "10.1.2.3", ""}).address == "10.1.2.3");  // the option wins
  // The variables do not turn another transport into a network one.
  const RunChannel local = applied({"localhost", "", ""});
  CHECK(local.address.empty());
  CHECK(local.discovery_server.empty());
  ::unsetenv("FDISIM_ADDRESS");
  ::unsetenv("FDISIM_DISCOVERY_SERVER");
}

TEST_CASE("bad transport options are refused, naming the option") {
  CHECK_THROWS_WITH(applied({"lab", "lab-host", ""}),
                    Catch::Contains("--address 'lab-host': expected an IPv4 address"));
  CHECK_THROWS_WITH(applied({"lab", "10.0.0.2", "10.0.0.1:99999"}),
                    Catch::Contains("--discovery-server '10.0.0.1:99999'"));
  CHECK_THROWS_WITH(applied({"lab", "10.0.0.2", "server:11811"}),
                    Catch::Contains("expected IPV4ADDRESS[:PORT]"));
  CHECK_THROWS_WITH(applied({"udp", "10.0.0.2", ""}),
                    Catch::Contains("--address and --discovery-server go with --transport lab"));
  CHECK_THROWS_WITH(applied({"tcp", "", ""}), Catch::Contains("transport 'tcp'"));
}

TEST_CASE("the launch passes its transport options on to its children") {
  CHECK(transport_arguments(applied({"localhost", "", ""})) ==
        std::vector<std::string>{"--transport", "localhost"});
  CHECK(transport_arguments(applied({"lab", "10.0.0.2", "10.0.0.1"})) ==
        std::vector<std::string>{"--transport", "lab", "--address", "10.0.0.2",
                                 "--discovery-server", "10.0.0.1"});
}
