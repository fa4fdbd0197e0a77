// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dds/participant.h"

namespace fdisim::launch {

struct Options {
  std::string scenario_path;
  std::string out;  ///< run directory (default runs/<scenario>-<UTC>)
  bool force = false;
  int domain = -1;          ///< -1: chosen from the pid
  std::uint64_t token = 0;  ///< 0: the domain when --domain is given, else unique
  dds::Transport transport = dds::Transport::localhost;
  std::string address;                ///< Transport::lab: this host's address (dds::RunChannel)
  std::string discovery_server;       ///< Transport::lab: ADDRESS:PORT, or empty for multicast
  std::vector<std::string> external;  ///< members the user starts by hand
  double join_timeout_s = 20;         ///< 60 with --secure unless given (docs/SECURITY.md)
  double stall_timeout_s = 5;
  int window = 256;
  double speed = 0;
  bool quiet = false;        ///< do not forward the children's stdout
  bool allow_large = false;  ///< write the run even when its files are estimated above 2 GiB
  bool secure = false;       ///< DDS-Security: authenticated, access-controlled, encrypted
  int view_port = -1;        ///< >= 0: serve the live view (app/view) on 127.0.0.1:port (0: any)
  double view_linger_s = 2;  ///< seconds the view stays up after the run
};

struct Result {
  int exit_code = 1;
  std::string run_dir;
  std::map<std::string, long> max_rss_kb;        ///< peak resident set of each child [KiB]
  std::map<std::string, double> cpu_s;           ///< user + system CPU time of each child [s]
  std::map<std::string, long> context_switches;  ///< voluntary + involuntary, of each child
};

/// Makes the run's credentials (with `secure`: dds/security/credentials.h) in the 0700
/// folder `<run dir>.partial-<pid>/credentials`, removed before the run directory is committed,
/// then starts the coordinator and one process per member (except the external ones) in their own
/// process group, forwards their output line by line with a `[name] ` prefix, and returns the
/// coordinator's verdict. Every child is reaped before it returns (SIGTERM, then SIGKILL);
/// shared-memory files our dead children left are removed.
Result run(const Options& options);

/// main() of `fdisim launch`.
int run_process(int argc, char** argv);

}  // namespace fdisim::launch
