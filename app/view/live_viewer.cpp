// SPDX-License-Identifier: MIT
#include "app/view/live_viewer.h"

#include <chrono>
#include <thread>

namespace fdisim::view {

LiveViewer::LiveViewer(const config::Scenario& scenario, const std::string& final_path,
                       const std::string& staging, const std::string& mode, int port)
    : live_(std::make_shared<LiveStatus>()) {
  live_->mode = mode;
  auto source = std::make_shared<RunSource>(
      final_path, staging, std::make_shared<const config::Scenario>(scenario), live_);
  server_ = std::make_unique<ViewServer>(std::vector<std::shared_ptr<RunSource>>{source}, port);
}

LiveViewer::~LiveViewer() = default;

void LiveViewer::finished(bool ok, double linger_s) {
  live_->state.store(ok ? 1 : 2);
  if (linger_s > 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(linger_s));
  }
  server_->stop();
}

}  // namespace fdisim::view
