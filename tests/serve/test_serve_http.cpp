// erl2d serve as its users meet it, through the real command on loopback: the pages, the live
// update, and what a hostile client tries (traversal, oversized requests, a flood, markup in
// names), after which the server still serves and nothing was written anywhere.
#include <catch2/catch.hpp>
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <map>
#include <regex>
#include <thread>
#include <vector>

#include "serve/serve_test_support.h"
#include "support/files.h"
#include "support/run_cli.h"

namespace fs = std::filesystem;
using erl2d::test::http_get;
using erl2d::test::http_raw;

namespace {

// Every path under `dir` with its size, time and bytes: equal before and after means nothing was
// written, renamed or removed there.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const fs::path& p = it->path();
    std::error_code ec;
    const auto status = fs::symlink_status(p, ec);
    std::string what = std::to_string(static_cast<int>(status.type()));
    if (fs::is_regular_file(status))
      what += ":" + std::to_string(fs::last_write_time(p).time_since_epoch().count()) + ":" + erl2d::test::slurp(p);
    out[fs::relative(p, dir).string()] = what;
  }
  return out;
}

struct Fixture {
  fs::path base, runs, cwd, home, secret;
  Fixture() {
    base = erl2d::test::fresh_dir("serve_http_" + std::to_string(::getpid()));
    runs = base / "runs";
    cwd = base / "cwd";
    home = base / "home";
    fs::create_directories(cwd);
    fs::create_directories(home);
    const auto r = erl2d::test::run_cli("run configs/smoke.toml --trials 0-1 --out '" + (runs / "smoke").string() + "'");
    REQUIRE(r.code == 0);
    // A folder whose name is markup, a config.toml that is a link out of the folder, a trial
    // folder that is a link out of its run folder.
    fs::create_directories(runs / "<script>alert(1)</script>");
    fs::copy(runs / "smoke" / "trial_00", runs / "<script>alert(1)</script>" / "trial_00", fs::copy_options::recursive);
    secret = base / "secret.txt";
    erl2d::test::spit(secret, "the secret no page shows\n");
    fs::remove(runs / "smoke" / "trial_01" / "config.toml");
    fs::create_symlink(secret, runs / "smoke" / "trial_01" / "config.toml");
    fs::create_directories(base / "outside");
    fs::copy(runs / "smoke" / "trial_00", base / "outside" / "trial_02", fs::copy_options::recursive);
    erl2d::test::spit(base / "outside" / "trial_02" / "episodes.csv", "the secret no page shows\n");
    fs::create_directory_symlink(base / "outside" / "trial_02", runs / "smoke" / "trial_02");
  }
  std::string args() const {
    return "'" + (runs / "smoke").string() + "' --label '<script>label(2)</script>=" +
           (runs / "<script>alert(1)</script>").string() + "'";
  }
};

}  // namespace

TEST_CASE("serve refuses traversal, oversized and hostile requests, keeps serving and writes nothing", "[serve]") {
  Fixture f;
  const auto runs_before = tree(f.base);
  {
    erl2d::test::ServeChild serve(ERL2D_CLI, f.args(), f.cwd, f.home);
    const int port = serve.port();
    CHECK(http_get(port, "/").status == 200);

    // Traversal: plain, encoded, double-encoded, absolute, and through links.
    for (const char* p : {"/../../etc/passwd", "/trial/0/0/file/../../../../etc/passwd",
                          "/trial/0/0/file/%2e%2e%2f%2e%2e%2f%2e%2e%2fetc%2fpasswd", "/trial/0/0/file/%2e%2e",
                          "/trial/0/0/file/%252e%252e%252fetc%252fpasswd", "/%2e%2e/%2e%2e/etc/passwd",
                          "//etc/passwd", "/etc/passwd", "/trial/0/0/file/..%5c..%5cetc%5cpasswd",
                          "/trial/0/1/file/config.toml", "/trial/0/2/file/episodes.csv", "/trial/0/2",
                          "/trial/0/0/file/%00generations.csv"}) {
      INFO(p);
      const auto a = http_get(port, p);
      CHECK((a.status == 404 || a.status == 400));
      CHECK(a.body.find("the secret") == std::string::npos);
      CHECK(a.body.find("root:") == std::string::npos);
    }
    CHECK(http_raw(port, "GET http://127.0.0.1/etc/passwd HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n").status == 404);
    // The trial folder that leads out is listed as such, its files never read.
    const auto overview = http_get(port, "/live/overview");
    CHECK(overview.body.find("a link that leads out of the run folder") != std::string::npos);
    CHECK(http_get(port, "/trial/0/0/file/generations.csv").status == 200);

    // Oversized and malformed requests.
    // cpp-httplib answers these two at its read timeout (5 s): both at once, beside the rest.
    auto big_header = std::async(std::launch::async, [port] {
      return http_get(port, "/", "X-Big: " + std::string(20000, 'a') + "\r\n").status;
    });
    auto long_uri = std::async(std::launch::async, [port] { return http_get(port, "/" + std::string(10000, 'x')).status; });
    std::string many;
    for (int i = 0; i < 100; ++i) many += "X-H" + std::to_string(i) + ": 1\r\n";
    CHECK(http_get(port, "/", many).status == 431);
    CHECK(http_raw(port, "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nContent-Length: 100000\r\n\r\n" +
                             std::string(100000, 'b'))
              .status == 413);
    CHECK(http_raw(port, "POST / HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\nContent-Length: 2\r\n\r\nhi").status == 405);
    CHECK(http_raw(port, "DELETE /trial/0/0 HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n").status == 405);
    const int cut = http_raw(port, "GET / HTTP/1.1\r\nHost", 1).status;  // cut short: refused or dropped, no harm
    CHECK((cut == 400 || cut == 0));
    CHECK(http_raw(port, "\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03", 1).status == 0);  // a TLS hello

    // DNS rebinding: a page elsewhere whose name now points at 127.0.0.1 sends its own Host.
    CHECK(http_get(port, "/live/overview", "").status == 200);  // Host: 127.0.0.1
    CHECK(http_raw(port, "GET /live/overview HTTP/1.1\r\nHost: evil.example:80\r\nConnection: close\r\n\r\n")
              .status == 403);
    CHECK(http_raw(port, "GET / HTTP/1.1\r\nHost: localhost:8080\r\nConnection: close\r\n\r\n").status == 200);
    CHECK(http_raw(port, "GET / HTTP/1.1\r\nHost: 127.evil.example\r\nConnection: close\r\n\r\n").status == 403);

    // Markup in names shows as text.
    const auto names = http_get(port, "/live/overview");
    CHECK(names.body.find("&lt;script&gt;alert(1)&lt;/script&gt;") != std::string::npos);
    CHECK(names.body.find("&lt;script&gt;label(2)&lt;/script&gt;") != std::string::npos);
    CHECK(names.body.find("<script>") == std::string::npos);
    const std::string compare = http_get(port, "/compare").body;
    CHECK(compare.find("&lt;script&gt;label(2)&lt;/script&gt;") != std::string::npos);  // the label is a group there
    CHECK(compare.find("<script>label") == std::string::npos);

    // 1,000 requests from 50 concurrent clients, over every kind of page.
    const std::vector<std::string> paths = {"/", "/live/overview", "/trial/0/0", "/live/trial/0/0",
                                            "/trial/0/0/report_fitness.svg", "/trial/0/0/sheet/2.svg",
                                            "/trial/0/0/best.svg", "/compare", "/compare/report_table.csv",
                                            "/state", "/app.js", "/trial/0/0/file/generations.csv",
                                            "/nothing/here"};
    std::atomic<int> ok{0}, wrong{0};
    std::vector<std::thread> clients;
    for (int c = 0; c < 50; ++c)
      clients.emplace_back([&, c] {
        for (int i = 0; i < 20; ++i) {
          const std::string& p = paths[static_cast<std::size_t>(c * 20 + i) % paths.size()];
          const int want = p == "/nothing/here" ? 404 : 200;
          (http_get(port, p).status == want ? ok : wrong)++;
        }
      });
    for (std::thread& t : clients) t.join();
    CHECK(ok == 1000);
    CHECK(wrong == 0);

    // Event streams never take the last worker: 6 of 8 open, the 7th is told 503, pages still load.
    std::vector<int> streams;
    for (int i = 0; i < 7; ++i) {
      const int fd = erl2d::test::open_event_stream(port, 5);
      REQUIRE(fd >= 0);
      char buf[512] = {};
      const ssize_t n = ::recv(fd, buf, sizeof buf - 1, 0);
      const std::string got(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
      INFO("stream " << i << ": " << got);
      CHECK(got.rfind(i < 6 ? "HTTP/1.1 200" : "HTTP/1.1 503", 0) == 0);
      streams.push_back(fd);
    }
    CHECK(http_get(port, "/live/overview").status == 200);
    for (const int fd : streams) ::close(fd);

    CHECK(big_header.get() == 400);
    CHECK(long_uri.get() == 414);
    CHECK(http_get(port, "/").status == 200);  // still serving after all of it
    CHECK(serve.stop() == 0);
    CHECK(serve.printed_after().find("stopped") != std::string::npos);
  }
  CHECK(tree(f.base) == runs_before);  // the folders, the working folder, HOME and TMPDIR
}

TEST_CASE("serve with --token answers only requests that carry it", "[serve]") {
  Fixture f;
  erl2d::test::ServeChild serve(ERL2D_CLI, f.args() + " --token", f.cwd, f.home);
  REQUIRE(serve.token().size() == 32);
  CHECK(http_get(serve.port(), "/").status == 403);
  CHECK(http_get(serve.port(), "/?token=" + std::string(32, '0')).status == 403);
  const auto with = http_get(serve.port(), "/?token=" + serve.token());
  CHECK(with.status == 200);
  CHECK(with.head.find("Set-Cookie: erl2d_token=" + serve.token()) != std::string::npos);
  CHECK(http_get(serve.port(), "/live/overview", "Cookie: erl2d_token=" + serve.token() + "\r\n").status == 200);
  CHECK(http_get(serve.port(), "/live/overview", "Cookie: erl2d_token=nope\r\n").status == 403);
}

TEST_CASE("serve shows a running trial's new generations as they come, and its end when killed", "[serve]") {
  const fs::path base = erl2d::test::fresh_dir("serve_live_" + std::to_string(::getpid()));
  fs::create_directories(base / "cwd");
  fs::create_directories(base / "home");
  // A run long enough to watch (about 0.1 s a generation); its pid from the shell that execs it.
  const std::string cmd = "cd '" ERL2D_SOURCE_DIR "' && sh -c 'echo $$; exec \"$0\" run configs/smoke.toml --trials 0 "
                          "--set experiment.generations=2000 --out \"$1\"' '" ERL2D_CLI "' '" +
                          (base / "run").string() + "' 2>&1";
  FILE* run = ::popen(cmd.c_str(), "r");
  REQUIRE(run);
  char line[256];
  REQUIRE(std::fgets(line, sizeof line, run));
  const pid_t pid = std::stoi(line);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(base / "run" / "trial_00" / "liveness.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  erl2d::test::ServeChild serve(ERL2D_CLI, "'" + (base / "run").string() + "'", base / "cwd", base / "home");
  const std::regex done("id=\"generations-done\">([0-9]+)<");
  auto generations = [&] {
    const std::string page = http_get(serve.port(), "/live/trial/0/0").body;
    std::smatch m;
    return std::regex_search(page, m, done) ? std::stoi(m[1]) : -1;
  };
  const int first = generations();
  CHECK(first >= 0);
  CHECK(http_get(serve.port(), "/live/overview").body.find(">running<") != std::string::npos);
  // The event stream says "change" again as generations come (the page's script then fetches its
  // live part), within 2 s.
  {
    const int fd = erl2d::test::open_event_stream(serve.port(), 2);
    REQUIRE(fd >= 0);
    std::string events;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    char buf[1024];
    while (erl2d::test::count(events, "event: change") < 2 && std::chrono::steady_clock::now() < until) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      events.append(buf, static_cast<std::size_t>(n));
    }
    ::close(fd);
    INFO(events);
    CHECK(erl2d::test::count(events, "event: change") >= 2);
  }
  // A new generation is on the page within 2 s of being written (the run writes one every ~0.1 s).
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  const int later = generations();
  CHECK(later > first);
  ::kill(pid, SIGKILL);
  ::pclose(run);
  std::string state;
  for (int i = 0; i < 40 && state.find(">killed<") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    state = http_get(serve.port(), "/live/overview").body;
  }
  CHECK(state.find(">killed<") != std::string::npos);
  CHECK(state.find("erl2d resume") != std::string::npos);
}

TEST_CASE("serve refuses no folder, a bad label and a port in use, with exit code 2", "[serve]") {
  const auto none = erl2d::test::run_cli("serve");
  CHECK(none.code == 2);
  CHECK(none.output.find("name at least one run folder") != std::string::npos);
  CHECK(erl2d::test::run_cli("serve --label nameonly").code == 2);
  const fs::path base = erl2d::test::fresh_dir("serve_port_" + std::to_string(::getpid()));
  erl2d::test::ServeChild first(ERL2D_CLI, "'" + (base / "no-run-yet").string() + "'", base, base);
  CHECK(http_get(first.port(), "/live/overview").body.find("no such folder") != std::string::npos);
  const auto second = erl2d::test::run_cli("serve /tmp --port " + std::to_string(first.port()));
  CHECK(second.code == 2);
  CHECK(second.output.find("cannot listen there") != std::string::npos);
}
