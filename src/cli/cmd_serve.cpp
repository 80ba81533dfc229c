// erl2d serve RUN_DIR... [--label NAME=DIR]... [--host 127.0.0.1] [--port 8080]: a read-only page
// over run folders (docs/serve.md): every run and trial with its state, a trial's curves, bodies
// and replays, live as the run writes them, and the comparison of every group. Runs until Ctrl-C
// (or SIGTERM), then exits 0.
#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "cli/commands.h"
#include "cli/decimal_option.h"
#include "core/error.h"
#include "exp/stop_signal.h"
#ifdef ERL2D_HAVE_SERVE
#include "serve/server.h"
#endif

namespace erl2d::cli {
namespace {

struct ServeArgs {
  std::vector<std::string> dirs;
  std::vector<std::string> labels;  // NAME=DIR
  std::string host = "127.0.0.1";
  int port = 8080;
  int threads = 8;
  bool token = false;
};

int run_serve(const ServeArgs& a) {
#ifndef ERL2D_HAVE_SERVE
  (void)a;
  throw InputError("serve: this erl2d was built without it (-DERL2D_SERVE=OFF; libcpp-httplib-dev, docs/building.md)");
#else
  serve::ServeOptions o;
  for (const std::string& d : a.dirs) o.folders.push_back({d, ""});
  for (const std::string& l : a.labels) {
    const auto eq = l.find('=');
    if (eq == 0 || eq == std::string::npos || eq + 1 == l.size())
      throw InputError(fmt::format("--label {}: expected NAME=DIR, e.g. --label mine=runs/mine", l));
    o.folders.push_back({l.substr(eq + 1), l.substr(0, eq)});
  }
  o.host = a.host;
  o.port = a.port;
  o.threads = a.threads;
  o.token = a.token;
  serve::Server server(o);
  const std::atomic<bool>& stop = exp::install_stop_signal_handlers();
  server.start();
  if (!serve::is_loopback(a.host))
    fmt::print(stderr,
               "erl2d serve: warning: --host {}: the page is visible to every machine that reaches this one; every "
               "request needs the token in the URL below\n",
               a.host);
  fmt::print("erl2d serve: {} ({} folder{}; read-only; Ctrl-C stops)\n", server.url(), o.folders.size(),
             o.folders.size() == 1 ? "" : "s");
  std::fflush(stdout);
  while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  server.stop();
  exp::uninstall_stop_signal_handlers();
  fmt::print("erl2d serve: stopped\n");
  return 0;
#endif
}

}  // namespace

Run setup_serve(CLI::App& sub) {
  auto a = std::make_shared<ServeArgs>();
  sub.add_option("dirs", a->dirs, "Run folders (or trial folders) to show");
  sub.add_option("--label", a->labels, "NAME=DIR: show DIR's trials as the group NAME in the comparison (repeatable)")
      ->allow_extra_args(false)
      ->take_all();
  sub.add_option("--host", a->host,
                 "Address to listen on (default 127.0.0.1, this machine only; any other needs the printed token)");
  add_decimal_option(sub, "--port", a->port, "Port (default 8080; 0: any free port)", 0, 65535);
  sub.add_flag("--token", a->token,
               "Need the printed token on loopback too (on a machine other people log in to, whose loopback they reach)");
  add_decimal_option(sub, "--threads", a->threads, "Request workers (default 8)", 3, 64);
  return [a] { return run_serve(*a); };
}

}  // namespace erl2d::cli
