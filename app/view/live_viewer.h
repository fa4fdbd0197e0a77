// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>

#include "app/view/run_source.h"
#include "app/view/view_server.h"
#include "config/scenario.h"

namespace fdisim::view {

/// `--view` of `fdisim run` and `fdisim launch`: the view server on the run this process
/// drives. progress() is one atomic store (the run's thread never waits for a viewer);
/// the server reads the files the recorder writes, on threads of its own.
class LiveViewer {
 public:
  /// `final_path`: the run directory once committed; `staging`: where it is written meanwhile.
  LiveViewer(const config::Scenario& scenario, const std::string& final_path,
             const std::string& staging, const std::string& mode, int port);
  ~LiveViewer();

  const std::string url() const { return server_->url(); }
  void progress(std::int64_t complete_step) { live_->complete_step.store(complete_step); }
  /// The run is over (its directory committed or kept): the page gets the final state for
  /// `linger_s` seconds of wall time, then the server stops.
  void finished(bool ok, double linger_s);

 private:
  std::shared_ptr<LiveStatus> live_;
  std::unique_ptr<ViewServer> server_;
};

}  // namespace fdisim::view
