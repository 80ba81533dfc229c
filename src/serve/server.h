#pragma once
// erl2d serve: a read-only web page over run folders (docs/serve.md), on cpp-httplib.
//
//   serve::Server s({.folders = {{"runs/course", ""}}, .port = 8080});
//   s.start();            // binds; InputError when the address is taken or not this machine's
//   fmt::print("{}\n", s.url());
//   s.wait();             // until stop() (another thread, a signal handler's flag, Python)
//
// Contract:
// - It only reads the folders (catalog.h) and writes nothing anywhere: no file, no lock, no
//   temporary; replays are computed in memory (replay_queue.h).
// - Requests are answered by `threads` workers; an event stream holds one, and at most
//   threads - 2 streams are open at once (the next is told 503 and its page polls instead), so
//   a stream never takes the last worker. Requests have at most 64 headers of at most 8 kB each
//   (431 otherwise), no body (413), and only GET and HEAD (405).
// - A host other than loopback (or `token`) needs the random token printed with the URL on every
//   request (a ?token= in the URL sets a cookie for the rest); loopback needs none by default, and
//   then answers only requests whose Host is this machine's own (no DNS rebinding).
// - stop() may be called from any thread, more than once; every call returns when the server has
//   stopped (a replay being computed is cancelled at its next episode).
// - Only what request_path.h routes is served: anything else is 404.
#include <memory>
#include <string>
#include <vector>

#include "serve/catalog.h"

namespace erl2d::serve {

struct ServeOptions {
  std::vector<ServedFolder> folders;  // the run (or trial) folders, in the order given
  std::string host = "127.0.0.1";     // listen address; anything but loopback needs the token
  int port = 8080;                    // 0: any free port (port() says which)
  int threads = 8;                    // request workers (>= 3)
  double refresh_s = 0.5;             // how often the folders are looked at, s
  bool token = false;                 // need the token on loopback too (a machine others log in to)
};

// True for a literal address of 127.0.0.0/8, ::1, and "localhost" (a name that merely starts with
// "127." is no loopback).
bool is_loopback(const std::string& host);

class Server {
 public:
  explicit Server(ServeOptions options);
  ~Server();  // stops
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  void start();
  void wait();
  void stop();

  int port() const;
  const std::string& token() const;  // "" when none is needed
  std::string url() const;           // http://HOST:PORT/ (with ?token=... when one is needed)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace erl2d::serve
