// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/view/run_source.h"

namespace httplib {
class Server;
}

// The live view's HTTP server (cpp-httplib, Debian's libcpp-httplib-dev): bound to 127.0.0.1
// only, on its own threads; it reads run directories (RunSource) and never makes a run wait.
// API (docs/VIEW.md): /api/runs, /api/run/<i>/meta, /api/run/<i>/status,
// /api/run/<i>/file/<name>?from=<byte>, /api/events (server-sent events: the status of every
// run twice a second); the page and its assets from the web folder (web_dir()).
namespace fdisim::view {

/// The folder of the page (index.html, view.js) with node_modules/uplot installed by
/// deploy/setup.sh: $FDISIM_WEB_DIR, else PREFIX/share/fdisim/web beside the installed
/// executable, else the source tree's app/view/web. Throws std::runtime_error saying what is
/// missing and how to install it.
std::string web_dir();

class ViewServer {
 public:
  /// Binds 127.0.0.1:`port` (0: any free port) and serves on a thread of its own. Throws
  /// std::runtime_error when the port cannot be bound or the web folder is missing.
  ViewServer(std::vector<std::shared_ptr<RunSource>> runs, int port);
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  int port() const { return port_; }
  std::string url() const;
  /// Stops serving (open event streams end within half a second); idempotent.
  void stop();

 private:
  std::vector<std::shared_ptr<RunSource>> runs_;
  std::string web_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::atomic<bool> stopping_{false};
  int port_ = 0;
};

}  // namespace fdisim::view
