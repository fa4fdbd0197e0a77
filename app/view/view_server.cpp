// SPDX-License-Identifier: MIT
#include "app/view/view_server.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

// cpp-httplib: Debian's header-only HTTP server (no hand-written HTTP parser here).
#include <httplib.h>
#include <nlohmann/json.hpp>

namespace fdisim::view {
namespace fs = std::filesystem;

namespace {

constexpr const char* kUplot = "node_modules/uplot/dist/uPlot.iife.min.js";

bool complete_web_dir(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "index.html", ec) && fs::exists(dir / kUplot, ec);
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string web_dir() {
  if (const char* env = std::getenv("FDISIM_WEB_DIR"); env && *env) {
    if (complete_web_dir(env)) return env;
    throw std::runtime_error(std::string("FDISIM_WEB_DIR=") + env + ": no index.html and " +
                             kUplot + " there");
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "fdisim" / "web";
    if (complete_web_dir(installed)) return installed.string();
  }
  const fs::path source = fs::path(FDISIM_SOURCE_DIR) / "app" / "view" / "web";
  if (complete_web_dir(source)) return source.string();
  throw std::runtime_error("the view's page is not installed: " + (source / kUplot).string() +
                           " is missing (run deploy/setup.sh, which runs npm ci in " +
                           source.string() + ")");
}

ViewServer::ViewServer(std::vector<std::shared_ptr<RunSource>> runs, int port)
    : runs_(std::move(runs)), web_(web_dir()), server_(std::make_unique<httplib::Server>()) {
  httplib::Server& s = *server_;
  auto file = [this](const std::string& relative, const char* type) {
    return [this, relative, type](const httplib::Request&, httplib::Response& res) {
      res.set_content(read_file(fs::path(web_) / relative), type);
      res.set_header("Cache-Control", "no-cache");
    };
  };
  s.Get("/", file("index.html", "text/html; charset=utf-8"));
  s.Get("/view.js", file("view.js", "text/javascript"));
  s.Get("/view.css", file("view.css", "text/css"));
  s.Get("/uplot.js", file(kUplot, "text/javascript"));
  s.Get("/uplot.css", file("node_modules/uplot/dist/uPlot.min.css", "text/css"));

  auto run_of = [this](const httplib::Request& req, httplib::Response& res) -> RunSource* {
    const std::size_t i = std::strtoul(req.matches[1].str().c_str(), nullptr, 10);
    if (i >= runs_.size()) {
      res.status = 404;
      res.set_content("no run " + req.matches[1].str() + "\n", "text/plain");
      return nullptr;
    }
    return runs_[i].get();
  };
  s.Get("/api/runs", [this](const httplib::Request&, httplib::Response& res) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t i = 0; i < runs_.size(); ++i) {
      list.push_back({{"index", i}, {"path", runs_[i]->path()}});
    }
    res.set_content(list.dump(), "application/json");
  });
  s.Get(R"(/api/run/(\d+)/meta)", [run_of](const httplib::Request& req, httplib::Response& res) {
    if (RunSource* r = run_of(req, res)) res.set_content(r->meta_json(), "application/json");
  });
  s.Get(R"(/api/run/(\d+)/status)", [run_of](const httplib::Request& req, httplib::Response& res) {
    if (RunSource* r = run_of(req, res)) res.set_content(r->status_json(), "application/json");
  });
  s.Get(R"(/api/run/(\d+)/file/([^/]+))",
        [run_of](const httplib::Request& req, httplib::Response& res) {
          RunSource* r = run_of(req, res);
          if (!r) return;
          const std::string name = req.matches[2];
          std::uint64_t from = 0;
          if (req.has_param("from"))
            from = std::strtoull(req.get_param_value("from").c_str(), nullptr, 10);
          std::uint64_t next = from;
          // At most 4 MiB per answer: the page asks again from X-Next-Offset.
          const auto text = r->read(name, from, std::uint64_t{4} << 20, &next);
          if (!text) {
            res.status = 404;
            res.set_content(name + ": no such file in the run (yet)\n", "text/plain");
            return;
          }
          res.set_header("X-Next-Offset", std::to_string(next));
          res.set_header("Access-Control-Expose-Headers", "X-Next-Offset");
          res.set_content(*text, "text/csv");
        });
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    res.set_chunked_content_provider(
        "text/event-stream", [this](std::size_t, httplib::DataSink& sink) {
          std::string data = "[";
          for (std::size_t i = 0; i < runs_.size(); ++i) {
            data += (i ? "," : "") + runs_[i]->status_json();
          }
          const std::string event = "event: status\ndata: " + data + "]\n\n";
          // A slow or gone client fails this write (after the socket's write timeout): the
          // stream ends; the run never waits for it.
          if (!sink.write(event.data(), event.size())) return false;
          for (int i = 0; i < 5 && !stopping_; ++i) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
          }
          if (stopping_) sink.done();
          return !stopping_.load();
        });
  });
  s.set_tcp_nodelay(true);  // headers and body go in two writes: no Nagle delay between them
  // No compression: Debian's cpp-httplib is built with brotli and gzip and compresses every
  // text answer, each event of the stream too, for a client that accepts it (Chromium does):
  // with a page open that was 14 % of a core, nearly all of it in brotli (perf), for bytes that
  // only cross the loopback. The library has no switch for it; it reads Accept-Encoding from
  // the request when it writes the answer, so the header is dropped before routing (the
  // Request is the server's own, not const).
  s.set_pre_routing_handler([](const httplib::Request& req, httplib::Response&) {
    const_cast<httplib::Request&>(req).headers.erase("Accept-Encoding");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_write_timeout(2, 0);
  s.set_read_timeout(5, 0);
  const std::string host = "127.0.0.1";
  if (port == 0) {
    port_ = s.bind_to_any_port(host);
  } else {
    port_ = s.bind_to_port(host, port) ? port : -1;
  }
  if (port_ <= 0) {
    throw std::runtime_error("view: cannot listen on 127.0.0.1:" + std::to_string(port) +
                             " (in use?)");
  }
  thread_ = std::thread([this] { server_->listen_after_bind(); });
}

ViewServer::~ViewServer() { stop(); }

std::string ViewServer::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

void ViewServer::stop() {
  if (stopping_.exchange(true)) return;
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

}  // namespace fdisim::view
