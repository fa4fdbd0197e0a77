// SPDX-License-Identifier: MIT
#include "dds/launch/launch.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "app/run/output_estimate.h"
#include "app/run/run_directory.h"
#include "app/view/live_viewer.h"
#include "app/view/run_report.h"
#include "components/assembly.h"
#include "components/block_params.h"
#include "config/config_error.h"
#include "config/diagnosers/external_kind.h"
#include "dds/coordinator/coordinator.h"
#include "dds/launch/coordinator_watch.h"
#include "dds/launch/domain_claim.h"
#include "dds/launch/shm_cleanup.h"
#include "dds/security/credentials.h"
#include "dds/security/run_grants.h"
#include "dds/transport_options.h"
#include "dds/wiring.h"

namespace fdisim::launch {
namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  std::string name;
  pid_t pid = -1;
  int out_fd = -1;
  int err_fd = -1;
  std::string out_buf, err_buf;
  bool reaped = false;
  int status = 0;
  long max_rss_kb = 0;
};

std::string self_exe() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find /proc/self/exe");
  buf[n] = '\0';
  return buf;
}

// Forks and execs `args` in process group `pgid` (0: a new group led by the child); `pass_fd`
// (if >= 0) becomes the child's fd kPassedFd.
constexpr int kPassedFd = 3;
Child spawn(const std::string& name, const std::vector<std::string>& args, pid_t pgid,
            int pass_fd = -1) {
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) {
    throw std::runtime_error("pipe failed");
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::setpgid(0, pgid);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // the launch died: do not linger as an orphan
    if (::getppid() != parent) ::_exit(127);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    const int devnull = ::open("/dev/null", O_RDONLY);
    ::dup2(devnull, 0);
    ::dup2(out[1], 1);
    ::dup2(err[1], 2);
    if (pass_fd >= 0) ::dup2(pass_fd, kPassedFd);  // dup2 clears close-on-exec
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "exec %s failed: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::setpgid(pid, pgid == 0 ? pid : pgid);  // both sides, against the race
  ::close(out[1]);
  ::close(err[1]);
  Child c;
  c.name = name;
  c.pid = pid;
  c.out_fd = out[0];
  c.err_fd = err[0];
  return c;
}

// Forwards complete lines with the child's prefix; `flush` also the last partial line.
void forward(Child& c, int fd, std::string& buf, FILE* to, bool quiet, bool flush) {
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n > 0) {
      buf.append(chunk, static_cast<std::size_t>(n));
      if (n == static_cast<ssize_t>(sizeof chunk)) continue;
    }
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR)) {
      ::close(fd);
      (fd == c.out_fd ? c.out_fd : c.err_fd) = -1;
      flush = true;
    }
    break;
  }
  std::size_t start = 0;
  for (std::size_t nl; (nl = buf.find('\n', start)) != std::string::npos; start = nl + 1) {
    if (!quiet || to == stderr) {
      std::fprintf(to, "[%s] %.*s\n", c.name.c_str(), static_cast<int>(nl - start),
                   buf.data() + start);
    }
  }
  buf.erase(0, start);
  if (flush && !buf.empty()) {
    if (!quiet || to == stderr) std::fprintf(to, "[%s] %s\n", c.name.c_str(), buf.c_str());
    buf.clear();
  }
  std::fflush(to);
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "status " + std::to_string(status);
}

}  // namespace

Result run(const Options& o) {
  Result result;
  const config::Scenario scenario = config::load_scenario(o.scenario_path);  // throws ConfigError
  run::refuse_large_output(scenario, o.allow_large);  // std::invalid_argument: bad input
  const std::vector<std::string> members = assembly::component_names(scenario);
  for (const auto& e : o.external) {
    if (std::find(members.begin(), members.end(), e) == members.end()) {
      throw std::invalid_argument("--external " + e + ": the scenario runs no such component");
    }
  }
  std::vector<std::string> own_process;  // kind external: fdisim has no code to start
  for (const config::DiagnoserSpec* d : config::external_diagnosers(scenario)) {
    own_process.push_back(d->name);
  }
  dds::RunChannel rc;
  rc.transport = o.transport;
  rc.address = o.address;
  rc.discovery_server = o.discovery_server;
  if (o.secure && !rc.discovery_server.empty()) {
    // Measured (tests/multihost): every member aborts in Fast DDS 2.9.1's
    // SecurityManager::encode_rtps_message (assertion receiving_list.size() > 0) when it talks
    // to a server that has no identity of the run.
    throw std::invalid_argument(
        "--discovery-server: Fast DDS's discovery server has no identity of this run, so an "
        "authenticated launch cannot use it; launch without --secure on a network you trust, or "
        "use multicast discovery (docs/SECURITY.md)");
  }
  std::string transport_text;  // for the hints printed below
  for (const std::string& a : dds::transport_arguments(rc)) transport_text += " " + a;
  // Without --domain: a domain no other claimant on this host holds (tests and other launches),
  // held until this launch returns.
  DomainClaim claim;
  if (o.domain < 0) {
    const int hint = 1 + static_cast<int>(::getpid() % dds::kMaxDomain);
    claim = DomainClaim::claim(1, dds::kMaxDomain, hint);
    if (!claim.held()) {
      std::fprintf(stderr, "[launch] every domain 1..%d is claimed (%s): using %d from the pid\n",
                   dds::kMaxDomain, DomainClaim::lock_dir().c_str(), hint);
    }
    rc.domain = claim.held() ? claim.domain() : hint;
  } else {
    rc.domain = o.domain;
  }
  rc.token = o.token != 0    ? o.token
             : o.domain >= 0 ? static_cast<std::uint64_t>(o.domain)
                             : (static_cast<std::uint64_t>(::getpid()) << 32) ^
                                   static_cast<std::uint64_t>(std::time(nullptr));
  const std::string out = o.out.empty() ? run::default_run_path(scenario.name) : o.out;
  run::RunDirectory dir(out, o.force);
  result.run_dir = out;
  if (o.view_port >= 0) view::web_dir();  // the page is installed: refused before any child
  // Every participant of the run authenticates with an identity made for this run alone.
  const std::string credentials = o.secure ? dir.staging() + "/credentials" : std::string();
  auto credentials_of = [&](const std::string& identity) {
    return credentials.empty() ? std::string() : credentials + "/" + identity;
  };
  if (!credentials.empty()) {
    for (const auto& m : members) {
      if (m == dds::security::kCoordinatorIdentity || m == dds::security::kCtlIdentity) {
        throw std::invalid_argument("a component named '" + m +
                                    "' clashes with the run's own identity of that name "
                                    "(rename it, or launch without --secure)");
      }
    }
    dds::security::write_run_credentials(credentials, rc.domain, dds::partition_of(rc),
                                         dds::security::run_grants(dds::wiring_of(scenario)));
  }

  // SIGCHLD, SIGINT, SIGTERM arrive through a signalfd in the poll loop.
  sigset_t mask, old_mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGCHLD);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigaddset(&mask, SIGHUP);
  ::sigprocmask(SIG_BLOCK, &mask, &old_mask);
  const int sfd = ::signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  const std::time_t started_at = std::time(nullptr) - 1;

  const std::string exe = self_exe();
  auto common = [&](std::vector<std::string> a) {
    a.insert(a.end(), {o.scenario_path, "--domain", std::to_string(rc.domain), "--token",
                       std::to_string(rc.token)});
    const std::vector<std::string> t = dds::transport_arguments(rc);
    a.insert(a.end(), t.begin(), t.end());
    return a;
  };
  auto with_credentials = [&](std::vector<std::string> a, const std::string& identity) {
    if (!credentials.empty()) a.insert(a.end(), {"--credentials", credentials_of(identity)});
    return a;
  };
  // How a hand-started participant authenticates, for the lines below.
  auto credentials_hint = [&](const std::string& identity) {
    return credentials.empty() ? std::string() : " --credentials " + credentials_of(identity);
  };
  std::vector<Child> children;
  std::vector<std::string> coord_args =
      with_credentials(common({exe, "coordinator"}), dds::security::kCoordinatorIdentity);
  coord_args.insert(
      coord_args.end(),
      {"--run-dir", dir.staging(), "--join-timeout", std::to_string(o.join_timeout_s),
       "--stall-timeout", std::to_string(o.stall_timeout_s), "--window", std::to_string(o.window),
       "--speed", std::to_string(o.speed), "--heartbeat-fd", std::to_string(kPassedFd)});
  int beat_pipe[2];
  if (::pipe2(beat_pipe, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("pipe failed");
  children.push_back(spawn("coordinator", coord_args, 0, beat_pipe[1]));
  ::close(beat_pipe[1]);
  CoordinatorWatch watch(beat_pipe[0], o.stall_timeout_s, o.join_timeout_s);
  const pid_t pgid = children.front().pid;
  for (const auto& name : members) {
    if (std::find(own_process.begin(), own_process.end(), name) != own_process.end()) {
      std::printf(
          "[launch] %s is an external diagnoser: start your process with domain %d, "
          "partition fdisim-%llu (docs/PROTOCOL.md)%s%s\n",
          name.c_str(), rc.domain, static_cast<unsigned long long>(rc.token),
          credentials.empty() ? "" : ", credentials ", credentials_of(name).c_str());
      continue;
    }
    if (std::find(o.external.begin(), o.external.end(), name) != o.external.end()) {
      std::printf(
          "[launch] %s is external: start it with\n[launch]   %s component %s %s --domain %d "
          "--token %llu%s%s\n",
          name.c_str(), exe.c_str(), name.c_str(), o.scenario_path.c_str(), rc.domain,
          static_cast<unsigned long long>(rc.token), transport_text.c_str(),
          credentials_hint(name).c_str());
      continue;
    }
    std::vector<std::string> args = with_credentials(common({exe, "component", name}), name);
    if (assembly::declaration(scenario, name).writes_files) {
      args.insert(args.end(), {"--record-dir", dir.staging()});
    }
    args.insert(args.end(), {"--join-timeout", std::to_string(o.join_timeout_s + 5),
                             "--stall-timeout", std::to_string(o.stall_timeout_s)});
    children.push_back(spawn(name, args, pgid));
  }
  // --view: it reads the run's files and the heartbeat's step; nothing here waits for it.
  // Started after the children, so that none of them inherits its sockets.
  std::unique_ptr<view::LiveViewer> viewer;
  if (o.view_port >= 0) {
    try {
      viewer =
          std::make_unique<view::LiveViewer>(scenario, out, dir.staging(), "launch", o.view_port);
      std::printf("[launch] view: %s\n", viewer->url().c_str());
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "[launch] %s: the run goes on without a view\n", e.what());
    }
  }
  if (!o.quiet) {
    // What `fdisim ctl` needs to find this run.
    std::printf(
        "[launch] run '%s': domain %d, token %llu, run id %llu (fdisim ctl ACTION NAME "
        "--domain %d --token %llu%s%s)\n",
        scenario.name.c_str(), rc.domain, static_cast<unsigned long long>(rc.token),
        static_cast<unsigned long long>(setup::run_id_for(scenario)), rc.domain,
        static_cast<unsigned long long>(rc.token), transport_text.c_str(),
        credentials_hint(dds::security::kCtlIdentity).c_str());
  }
  std::fflush(stdout);

  bool interrupted = false;
  int coordinator_code = -1;
  const Clock::time_point never = Clock::time_point::max();
  Clock::time_point term_at = never, kill_at = never;
  std::chrono::milliseconds kill_grace{2000};
  auto alive = [&] {
    int n = 0;
    for (const auto& c : children) n += c.reaped ? 0 : 1;
    return n;
  };
  auto open_fds = [&] {
    int n = 0;
    for (const auto& c : children) n += (c.out_fd >= 0) + (c.err_fd >= 0);
    return n;
  };
  while (alive() > 0 || open_fds() > 0) {
    std::vector<pollfd> fds{{sfd, POLLIN, 0}};
    if (watch.fd() >= 0) fds.push_back({watch.fd(), POLLIN, 0});
    for (const auto& c : children) {
      if (c.out_fd >= 0) fds.push_back({c.out_fd, POLLIN, 0});
      if (c.err_fd >= 0) fds.push_back({c.err_fd, POLLIN, 0});
    }
    ::poll(fds.data(), fds.size(), 100);
    watch.read();
    if (viewer) viewer->progress(watch.complete_step());
    for (std::size_t i = 1; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      for (auto& c : children) {
        if (fds[i].fd == c.out_fd)
          forward(c, c.out_fd, c.out_buf, stdout, o.quiet, false);
        else if (fds[i].fd == c.err_fd)
          forward(c, c.err_fd, c.err_buf, stderr, o.quiet, false);
      }
    }
    signalfd_siginfo si;
    while (::read(sfd, &si, sizeof si) == static_cast<ssize_t>(sizeof si)) {
      if (si.ssi_signo == SIGCHLD) continue;
      if (interrupted) {  // a second Ctrl-C: no more patience
        ::kill(-pgid, SIGKILL);
        continue;
      }
      interrupted = true;
      std::fprintf(stderr, "[launch] interrupted: stopping the run\n");
      if (!children.front().reaped) ::kill(children.front().pid, SIGINT);
      if (term_at == never) term_at = Clock::now() + std::chrono::seconds(5);
    }
    for (;;) {
      int status = 0;
      rusage ru{};
      const pid_t pid = ::wait4(-1, &status, WNOHANG, &ru);
      if (pid <= 0) break;
      for (auto& c : children) {
        if (c.pid != pid) continue;
        c.reaped = true;
        c.status = status;
        c.max_rss_kb = ru.ru_maxrss;
        result.max_rss_kb[c.name] = ru.ru_maxrss;
        result.cpu_s[c.name] =
            static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
            1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
        result.context_switches[c.name] = ru.ru_nvcsw + ru.ru_nivcsw;
        if (c.name == "coordinator") {
          coordinator_code = WIFEXITED(status) ? WEXITSTATUS(status) : coordinator::kFailed;
          if (!WIFEXITED(status)) {
            std::fprintf(stderr, "[launch] coordinator %s\n", describe(status).c_str());
            watch.died("the coordinator was " + describe(status));
          }
          // The members got END or ABORT and leave by themselves; after a failure one of them
          // may be stopped or hung, so wait less before SIGTERM (with SIGCONT) and SIGKILL:
          // the stall verdict must reach the user within the stall timeout plus a second, and
          // on a loaded machine the coordinator's own exit already takes part of that second.
          // SIGTERM still lets every member flush its files.
          const bool ok = coordinator_code == coordinator::kOk;
          const auto grace = std::chrono::milliseconds(ok ? 3000 : 150);
          if (term_at == never || term_at > Clock::now() + grace) term_at = Clock::now() + grace;
          kill_grace = std::chrono::milliseconds(ok ? 2000 : 300);
        } else if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
          std::fprintf(stderr, "[launch] %s %s\n", c.name.c_str(), describe(status).c_str());
        }
      }
    }
    const auto now = Clock::now();
    if (!children.front().reaped && watch.stalled(now)) {
      // Members wait on grants that will not come: end them all (they flush their files).
      std::fprintf(stderr, "[launch] %s\n", watch.reason().c_str());
      // Killed outright (SIGKILL ends a stopped process too): woken by SIGTERM it would report
      // an interruption, not its stall.
      ::kill(children.front().pid, SIGKILL);
      term_at = now;
      kill_grace = std::chrono::milliseconds(300);
    }
    if (now >= term_at && alive() > 0) {
      for (const auto& c : children) {
        if (!c.reaped) std::fprintf(stderr, "[launch] terminating %s\n", c.name.c_str());
      }
      ::kill(-pgid, SIGTERM);
      ::kill(-pgid, SIGCONT);  // a stopped child handles SIGTERM only once continued
      term_at = never;
      kill_at = now + kill_grace;
    }
    if (now >= kill_at && alive() > 0) {
      ::kill(-pgid, SIGKILL);
      kill_at = never;
    }
  }
  ::close(sfd);
  ::sigprocmask(SIG_SETMASK, &old_mask, nullptr);

  const int removed = remove_stale_shm(started_at, rc.domain);
  if (removed > 0) {
    std::fprintf(stderr, "[launch] removed %d stale shared-memory file(s) of dead processes\n",
                 removed);
  }
  // The identities die with the run: nobody may join it, or another run, with them.
  if (!credentials.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(credentials, ec);
    if (ec)
      std::fprintf(stderr, "[launch] cannot remove %s: %s\n", credentials.c_str(),
                   ec.message().c_str());
  }
  const bool summarised = std::filesystem::exists(dir.staging() + "/summary.json");
  if (!summarised && coordinator_code != coordinator::kBadInput && !interrupted) {
    // The coordinator died or stalled before its summary: the run is kept with the verdict, the
    // error and the last step every member completed, as far as the coordinator told (issue 24).
    const std::string error = !watch.reason().empty() ? watch.reason()
                                                      : "the coordinator exited with code " +
                                                            std::to_string(coordinator_code) +
                                                            " without writing its summary";
    write_failed_summary(dir.staging(), scenario, error, watch.complete_step());
    coordinator_code = coordinator::kFailed;
  }
  if (std::filesystem::exists(dir.staging() + "/summary.json")) {
    // report.html (docs/VIEW.md); never fails the run.
    const std::string why = view::write_report_of_run(dir.staging());
    if (!why.empty() && !o.quiet)
      std::fprintf(stderr, "[launch] no report.html: %s\n", why.c_str());
    dir.commit();
    if (!o.quiet || !summarised) std::printf("[launch] run directory: %s\n", out.c_str());
  }
  result.exit_code = coordinator_code < 0 ? coordinator::kFailed : coordinator_code;
  if (interrupted && result.exit_code == coordinator::kOk)
    result.exit_code = coordinator::kInterrupted;
  if (viewer)
    viewer->finished(result.exit_code == coordinator::kOk, interrupted ? 0 : o.view_linger_s);
  return result;
}

int run_process(int argc, char** argv) {
  CLI::App app{"fdisim launch: the coordinator and one process per component on this host"};
  Options o;
  dds::TransportArgs transport;
  bool realtime = false;
  app.add_option("scenario", o.scenario_path, "Scenario file (YAML)")->required();
  app.add_option("--out", o.out, "Run directory (default: runs/<scenario>-<UTC time>)");
  app.add_flag("--force", o.force, "Replace the run directory if it exists");
  app.add_flag("--allow-large", o.allow_large,
               "Write the run even when it is estimated above 2 GiB of files");
  app.add_option("--domain", o.domain, "DDS domain id (default: a free one, claimed on this host)")
      ->check(CLI::Range(0, dds::kMaxDomain));
  app.add_option("--token", o.token,
                 "Run token (partition; default: the domain when --domain is set)");
  dds::add_transport_options(app, transport);
  app.add_option("--external", o.external, "A member started by hand (repeatable)");
  app.add_option("--join-timeout", o.join_timeout_s, "Seconds for every member to join");
  app.add_option("--stall-timeout", o.stall_timeout_s, "Seconds without a report that end the run");
  app.add_option("--window", o.window, "Grant window [steps]; 1 = lockstep")
      ->check(CLI::Range(1, 512));
  app.add_option("--speed", o.speed,
                 "Pace at this factor of real time (default: as fast as possible)");
  app.add_flag("--realtime", realtime, "Pace at real time");
  app.add_flag("-q,--quiet", o.quiet, "Do not forward the children's standard output");
  app.add_flag("--secure", o.secure,
               "DDS-Security: every participant authenticated with an identity made for this run, "
               "publishing only its own topics, all traffic encrypted (docs/SECURITY.md)");
  bool view = false;
  int view_port = 0;
  app.add_flag("--view", view,
               "Serve the live web view of this run on 127.0.0.1 while it runs (docs/VIEW.md)");
  app.add_option("--view-port", view_port, "Port of --view (default 0: any free port)")
      ->check(CLI::Range(0, 65535));
  app.add_option("--view-linger", o.view_linger_s,
                 "Seconds the view stays up after the run (default 2)")
      ->check(CLI::Range(0.0, 3600.0));
  try {
    app.parse(argc, argv);
    dds::RunChannel rc;
    dds::apply_transport_options(transport, rc);
    o.transport = rc.transport;
    o.address = rc.address;
    o.discovery_server = rc.discovery_server;
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : coordinator::kBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "fdisim launch: %s\n", e.what());
    return coordinator::kBadInput;
  }
  if (realtime) o.speed = 1.0;
  // Fast DDS's handshake resends back off to 31.5 s (docs/SECURITY.md, "Why 60 s").
  if (o.secure && app.count("--join-timeout") == 0) o.join_timeout_s = 60;
  if (view) o.view_port = view_port;
  try {
    return run(o).exit_code;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "fdisim launch: %s\n", e.what());
    return coordinator::kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fdisim launch: %s\n", e.what());
    return coordinator::kBadInput;
  }
}

}  // namespace fdisim::launch
