#include "serve/server.h"

#include <fmt/format.h>
#include <httplib.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <map>
#include <random>
#include <thread>

#include "core/error.h"
#include "core/file_io.h"
#include "picture/figure_bytes.h"
#include "picture/generation_sheet.h"
#include "report/report_csv.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/trial_files.h"
#include "serve/comparison.h"
#include "serve/pages.h"
#include "serve/replay_queue.h"
#include "serve/request_path.h"

namespace erl2d::serve {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxHeaders = 64;
constexpr std::size_t kMaxFileBytes = std::size_t{256} << 20;  // runfolder's table limit
constexpr std::size_t kMaxCached = 256;

std::string random_token() {
  std::random_device device;  // getrandom(2): not on any simulated path
  std::string out;
  for (int i = 0; i < 4; ++i) out += fmt::format("{:08x}", device());
  return out;
}

// Constant-time comparison of a token (a timing difference tells nothing of it).
bool same_token(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string cookie_token(const httplib::Request& req) {
  const std::string cookies = req.get_header_value("Cookie");
  const std::string key = "erl2d_token=";
  for (std::size_t at = cookies.find(key); at != std::string::npos; at = cookies.find(key, at + 1)) {
    if (at > 0 && cookies[at - 1] != ' ' && cookies[at - 1] != ';') continue;
    const std::size_t end = cookies.find(';', at);
    return cookies.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
  }
  return "";
}

const char* mime_of(const std::string& extension) {
  if (extension == "svg") return "image/svg+xml";
  if (extension == "png") return "image/png";
  if (extension == "pdf") return "application/pdf";
  if (extension == "csv") return "text/csv; charset=utf-8";
  if (extension == "json") return "application/json";
  return "text/plain; charset=utf-8";
}

picture::FigureFormat format_of(const std::string& extension) {
  return extension == "png" ? picture::FigureFormat::kPng
         : extension == "pdf" ? picture::FigureFormat::kPdf
                              : picture::FigureFormat::kSvg;
}

// The calling thread at nice 10 (Linux: per thread); best effort.
bool lower_priority() {
  return setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 10) == 0;
}

struct NotFound : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace

bool is_loopback(const std::string& host) {
  if (host == "localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;  // 127.0.0.0/8
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

struct Server::Impl {
  ServeOptions options;
  Catalog catalog;
  ReplayQueue replays;
  httplib::Server http;
  std::string token;
  int port = 0;
  std::atomic<int> streams{0};
  std::atomic<bool> stopping{false};
  std::thread listener, watcher;
  std::mutex done_mutex;
  std::condition_variable done_cv;  // the listener ended, or stop() began or ended
  bool listening_done = false;
  bool started = false, stopped = false;  // under done_mutex
  std::mutex stop_mutex;
  std::mutex cache_mutex;
  std::map<std::string, std::pair<std::uint64_t, std::string>> cache;  // path -> (catalogue version, bytes)

  explicit Impl(ServeOptions o) : options(std::move(o)), catalog(options.folders) {}

  // Bytes made once per catalogue version (figures, the comparison).
  std::string cached(const std::string& key, std::uint64_t version, const std::function<std::string()>& make) {
    {
      std::lock_guard<std::mutex> lock(cache_mutex);
      const auto it = cache.find(key);
      if (it != cache.end() && it->second.first == version) return it->second.second;
    }
    std::string bytes = make();
    std::lock_guard<std::mutex> lock(cache_mutex);
    if (cache.size() >= kMaxCached) cache.clear();
    cache[key] = {version, bytes};
    return bytes;
  }

  static const TrialView& trial_of(const CatalogState& s, const Route& r) {
    const TrialView* t = s.find(r.run, r.trial);
    if (!t || t->outside) throw NotFound(fmt::format("no trial {} in run {}", r.trial, r.run));
    return *t;
  }

  static const report::TrialTable& table_of(const TrialView& t) {
    if (!t.table) throw NotFound(fmt::format("trial {} has no readable results: {}", t.trial, t.detail));
    return *t.table;
  }

  void answer(const Route& r, const httplib::Request& req, httplib::Response& res) {
    const std::shared_ptr<const CatalogState> s = catalog.state();
    const char* html = "text/html; charset=utf-8";
    switch (r.page) {
      case Page::kOverview: res.set_content(overview_page(*s), html); return;
      case Page::kLiveOverview: res.set_content(overview_live(*s), html); return;
      case Page::kTrial: res.set_content(trial_page(*s, trial_of(*s, r)), html); return;
      case Page::kLiveTrial: res.set_content(trial_live(*s, trial_of(*s, r)), html); return;
      case Page::kScript: res.set_content(page_script(), "text/javascript; charset=utf-8"); return;
      case Page::kStyle: res.set_content(page_style(), "text/css; charset=utf-8"); return;
      case Page::kState: res.set_content(fmt::format("{{\"version\": {}}}", s->version), "application/json"); return;
      case Page::kEvents: events(res); return;
      case Page::kCompare:
        res.set_content(cached(req.path, s->version, [&] { return compare_page(*s, comparison_of(*s)); }), html);
        return;
      case Page::kCompareFile: {
        const std::string bytes = cached(req.path, s->version, [&]() -> std::string {
          const Figures f = comparison_of(*s);
          if (!f.summary) throw NotFound(f.error);
          if (r.name == "report_curves") return report::curves_csv(*f.summary, f.gait);
          if (r.name == "report_table") return report::table_csv(*f.summary, f.gait);
          const std::optional<report::Figure> fig = figure_of(f, r.name);
          if (!fig) throw NotFound(fmt::format("the groups have no {} figure", r.name));
          return picture::figure_bytes(*fig, format_of(r.extension));
        });
        res.set_content(bytes, mime_of(r.extension));
        if (r.extension != "svg")
          res.set_header("Content-Disposition", fmt::format("attachment; filename=\"{}.{}\"", r.name, r.extension));
        return;
      }
      case Page::kTrialFigure: {
        const TrialView& t = trial_of(*s, r);
        res.set_content(cached(req.path, s->version, [&] {
                          const std::optional<report::Figure> fig = figure_of(trial_figures(t), r.name);
                          if (!fig) throw NotFound(fmt::format("trial {} has no {} figure", t.trial, r.name));
                          return report::figure_svg(*fig);
                        }),
                        mime_of("svg"));
        return;
      }
      case Page::kSheet: {
        const TrialView& t = trial_of(*s, r);
        table_of(t);
        res.set_content(cached(req.path, s->version, [&] { return picture::generation_sheet(t.dir, r.generation, 5).svg; }),
                        mime_of("svg"));
        return;
      }
      case Page::kBestBody: {
        const TrialView& t = trial_of(*s, r);
        const report::TrialTable& table = table_of(t);
        if (table.rows.empty()) throw NotFound("no generation finished yet");
        res.set_content(cached(req.path, s->version,
                               [&] {
                                 // The best of all generations so far: the best of each generation's bests.
                                 std::vector<runfolder::GenerationRow> bests;
                                 for (const GenerationBest& g : generation_bests(table)) bests.push_back(g.best);
                                 const runfolder::GenerationRow& b = bests[runfolder::best_of_generation(bests)];
                                 return picture::individual_body_svg(
                                     t.dir, b,
                                     fmt::format("best so far: #{} of generation {}, fitness {} m, {} segments",
                                                 b.individual, b.generation, b.fitness, b.segments));
                               }),
                        mime_of("svg"));
        return;
      }
      case Page::kReplay: {
        const TrialView& t = trial_of(*s, r);
        if (r.generation >= table_of(t).generations)
          throw NotFound(fmt::format("generation {} has not finished (trial {} has {})", r.generation, t.trial,
                                     t.generations_done()));
        const ReplayAnswer a = replays.ask(t.dir, r.generation);
        if (a.kind == ReplayAnswer::kReady) {
          res.set_header("X-Erl2d-Replay-Check", a.check);
          res.set_content(a.svg, mime_of("svg"));
        } else if (a.kind == ReplayAnswer::kPending) {
          res.status = 202;
          res.set_content(fmt::format("replaying generation {}'s best from its snapshot ({} in the queue)...",
                                      r.generation, a.waiting),
                          "text/plain; charset=utf-8");
        } else {
          res.status = 409;
          res.set_content(fmt::format("no replay of generation {}: {}", r.generation, a.reason),
                          "text/plain; charset=utf-8");
        }
        return;
      }
      case Page::kTrialFile: {
        const TrialView& t = trial_of(*s, r);
        // A plain file inside the folder serve was given (a link that leads out is refused).
        const fs::path p = fs::path(t.dir) / r.name;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec) || !inside(s->runs[static_cast<std::size_t>(r.run)].dir, p.string()))
          throw NotFound(fmt::format("{}: no such file in trial {}", r.name, t.trial));
        const std::string ext = fs::path(r.name).extension().string().substr(1);
        res.set_content(read_file(p.string(), kMaxFileBytes, "results file"),
                        ext == "toml" ? "text/plain; charset=utf-8" : mime_of(ext));
        return;
      }
    }
  }

  // Server-Sent Events: "change" with the catalogue's version now and whenever it changes, a
  // comment every 5 s otherwise (which also notices a client gone).
  void events(httplib::Response& res) {
    if (++streams > options.threads - 2) {
      --streams;
      res.status = 503;
      res.set_content("every event stream is taken: the page polls /state instead", "text/plain; charset=utf-8");
      return;
    }
    res.set_header("Cache-Control", "no-store");
    auto seen = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, seen](std::size_t, httplib::DataSink& sink) {
          if (stopping) return false;
          const std::uint64_t v = *seen == 0 ? catalog.state()->version
                                             : catalog.wait_for_change(*seen, std::chrono::seconds(5));
          if (stopping || !sink.is_writable()) return false;
          const std::string message = v != *seen ? fmt::format("event: change\ndata: {}\n\n", v) : ": still here\n\n";
          *seen = v;
          return sink.write(message.data(), message.size());
        },
        [this](bool) { --streams; });
  }

  void handle(const httplib::Request& req, httplib::Response& res) {
    // Answering the page is never as urgent as a run on the same machine (nice 10 on this worker).
    static thread_local const bool lowered = lower_priority();
    (void)lowered;
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Referrer-Policy", "no-referrer");
    res.set_header("Content-Security-Policy",
                   "default-src 'self'; img-src 'self' data:; style-src 'self' 'unsafe-inline'; script-src 'self'");
    const std::optional<Route> route = route_of(req.path);
    try {
      if (!route) throw NotFound(fmt::format("{}: nothing here", req.path));
      answer(*route, req, res);
      if (route->page != Page::kEvents && route->page != Page::kReplay) res.set_header("Cache-Control", "no-cache");
    } catch (const NotFound& e) {
      res.status = 404;
      res.set_content(error_page(404, e.what()), "text/html; charset=utf-8");
    } catch (const InputError& e) {  // a file of the folder that does not read
      res.status = 404;
      res.set_content(error_page(404, e.what()), "text/html; charset=utf-8");
    } catch (const std::exception& e) {
      res.status = 500;
      res.set_content(error_page(500, e.what()), "text/html; charset=utf-8");
    }
  }

  httplib::Server::HandlerResponse screen(const httplib::Request& req, httplib::Response& res) {
    auto refuse = [&](int status, const std::string& why) {
      res.status = status;
      res.set_header("Connection", "close");  // an unread body must not be taken for the next request
      res.set_content(error_page(status, why), "text/html; charset=utf-8");
      return httplib::Server::HandlerResponse::Handled;
    };
    if (req.headers.size() > kMaxHeaders)
      return refuse(431, fmt::format("{} headers (at most {})", req.headers.size(), kMaxHeaders));
    if (req.method != "GET" && req.method != "HEAD") return refuse(405, "the page is read-only: GET and HEAD only");
    const std::string length = req.get_header_value("Content-Length");
    if (!req.body.empty() || (!length.empty() && length != "0") || req.has_header("Transfer-Encoding"))
      return refuse(413, "a request has no body here");
    if (token.empty()) {
      // Without a token only this machine's own names: a web page elsewhere that rebinds its DNS
      // name to 127.0.0.1 sends its own name as Host, and is refused.
      std::string host = req.get_header_value("Host");
      if (!host.empty() && host.front() == '[') host = host.substr(1, host.find(']') - 1);
      else host = host.substr(0, host.rfind(':') == std::string::npos ? host.size() : host.rfind(':'));
      if (!is_loopback(host))
        return refuse(403, fmt::format("Host {}: without a token this page answers only to this machine's own "
                                       "addresses (127.0.0.1, localhost, [::1])",
                                       req.get_header_value("Host")));
      return httplib::Server::HandlerResponse::Unhandled;
    }
    if (req.has_param("token") && same_token(req.get_param_value("token"), token)) {
      res.set_header("Set-Cookie", fmt::format("erl2d_token={}; HttpOnly; SameSite=Strict; Path=/", token));
      return httplib::Server::HandlerResponse::Unhandled;
    }
    if (same_token(cookie_token(req), token)) return httplib::Server::HandlerResponse::Unhandled;
    return refuse(403, "this page needs the token erl2d serve printed with its URL (?token=...)");
  }
};

Server::Server(ServeOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& i = *impl_;
  if (i.options.threads < 3) throw InputError(fmt::format("threads {}: at least 3", i.options.threads));
  if (i.options.folders.empty()) throw InputError("serve: name at least one run folder (RUN_DIR or --label NAME=DIR)");
  if (i.options.token || !is_loopback(i.options.host)) i.token = random_token();
  const int threads = i.options.threads;
  i.http.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  // SO_REUSEADDR (a restart finds its port free at once) but not cpp-httplib's default SO_REUSEPORT,
  // with which a second erl2d serve on the same port would bind too and share the requests.
  i.http.set_socket_options([](socket_t sock) {
    int yes = 1;
    (void)setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  i.http.set_payload_max_length(4096);
  // An idle keep-alive connection holds a worker: let it go after 2 s and 20 requests.
  i.http.set_keep_alive_max_count(20);
  i.http.set_keep_alive_timeout(2);
  i.http.set_read_timeout(5, 0);
  i.http.set_write_timeout(5, 0);
  i.http.set_pre_routing_handler([&i](const httplib::Request& q, httplib::Response& r) { return i.screen(q, r); });
  const auto handler = [&i](const httplib::Request& q, httplib::Response& r) { i.handle(q, r); };
  i.http.Get(".*", handler);
  i.http.set_error_handler([](const httplib::Request& q, httplib::Response& r) {
    if (r.body.empty()) r.set_content(error_page(r.status, fmt::format("{} {}", q.method, q.path)), "text/html; charset=utf-8");
  });
}

Server::~Server() { stop(); }

void Server::start() {
  Impl& i = *impl_;
  i.catalog.refresh();
  {
    std::lock_guard<std::mutex> lock(i.done_mutex);
    i.started = true;
  }  // the first page shows the folders as they are
  if (i.options.port == 0) {
    i.port = i.http.bind_to_any_port(i.options.host);
  } else {
    i.port = i.http.bind_to_port(i.options.host, i.options.port) ? i.options.port : -1;
  }
  if (i.port <= 0)
    throw InputError(fmt::format("--host {} --port {}: cannot listen there (in use, or not an address of this machine)",
                                 i.options.host, i.options.port));
  i.watcher = std::thread([&i] {
    // Looking at the folders is the server's only steady work: at a lower priority than a run.
    lower_priority();
    while (!i.stopping) {
      i.catalog.refresh();
      std::unique_lock<std::mutex> lock(i.done_mutex);
      i.done_cv.wait_for(lock, std::chrono::duration<double>(i.options.refresh_s), [&i] { return i.stopping.load(); });
    }
  });
  i.listener = std::thread([&i] {
    i.http.listen_after_bind();
    std::lock_guard<std::mutex> lock(i.done_mutex);
    i.listening_done = true;
    i.done_cv.notify_all();
  });
  // cpp-httplib's stop() does nothing until its loop runs: return only once it does (or ended).
  while (!i.http.is_running()) {
    {
      std::lock_guard<std::mutex> lock(i.done_mutex);
      if (i.listening_done) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

void Server::wait() {
  Impl& i = *impl_;
  std::unique_lock<std::mutex> lock(i.done_mutex);
  i.done_cv.wait(lock, [&i] { return i.listening_done || i.stopped || !i.started; });
}

void Server::stop() {
  Impl& i = *impl_;
  std::lock_guard<std::mutex> once(i.stop_mutex);  // a second caller waits until the first is done
  if (i.stopped) return;
  i.stopping = true;
  {
    std::lock_guard<std::mutex> lock(i.done_mutex);
    i.done_cv.notify_all();
  }
  i.catalog.wake_all();
  i.replays.cancel();
  i.http.stop();
  if (i.listener.joinable()) i.listener.join();
  if (i.watcher.joinable()) i.watcher.join();
  std::lock_guard<std::mutex> lock(i.done_mutex);
  i.stopped = true;
  i.done_cv.notify_all();
}

int Server::port() const { return impl_->port; }
const std::string& Server::token() const { return impl_->token; }

std::string Server::url() const {
  const std::string& host = impl_->options.host;
  const std::string shown = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  return fmt::format("http://{}:{}/{}", shown, impl_->port, impl_->token.empty() ? "" : "?token=" + impl_->token);
}

}  // namespace erl2d::serve
