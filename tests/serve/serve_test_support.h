#pragma once
// What the serve tests share: a raw HTTP client (so a test sends exactly the bytes it means,
// malformed ones included), and `erl2d serve` as a child process in folders of the test's choosing.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace erl2d::test {

struct HttpAnswer {
  int status = 0;  // 0: no answer (connection refused, closed or timed out first)
  std::string head, body;
};

// Sends `request` as it is to 127.0.0.1:port and reads until the server closes (at most `seconds`).
// The socket stays open for writing: cpp-httplib drops a connection whose peer half-closed it.
inline HttpAnswer http_raw(int port, const std::string& request, int seconds = 10) {
  HttpAnswer a;
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return a;
  timeval tv{seconds, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(fd);
    return a;
  }
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may refuse before reading everything (an oversized header)
    sent += static_cast<std::size_t>(n);
  }
  std::string all;
  char buf[65536];
  for (ssize_t n; (n = ::recv(fd, buf, sizeof buf, 0)) > 0;) all.append(buf, static_cast<std::size_t>(n));
  ::close(fd);
  const std::size_t end = all.find("\r\n\r\n");
  if (all.rfind("HTTP/1.1 ", 0) != 0 || end == std::string::npos) return a;
  a.status = std::stoi(all.substr(9, 3));
  a.head = all.substr(0, end);
  a.body = all.substr(end + 4);
  return a;
}

// A socket that has asked for /events (the caller reads the stream and closes it); -1 on failure.
inline int open_event_stream(int port, int seconds) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) return -1;
  const std::string req = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  if (::send(fd, req.data(), req.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(req.size())) return -1;
  timeval tv{seconds, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  return fd;
}

inline HttpAnswer http_get(int port, const std::string& path, const std::string& headers = "") {
  return http_raw(port, "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" + headers + "\r\n");
}

// `erl2d serve ARGS --port 0` run from `cwd` with HOME and TMPDIR set to `home` (so that anything
// it wrote would show there); stopped with SIGTERM when destroyed.
class ServeChild {
 public:
  ServeChild(const std::string& cli, const std::string& args, const std::filesystem::path& cwd,
             const std::filesystem::path& home) {
    const std::string cmd = "cd '" + cwd.string() + "' && HOME='" + home.string() + "' TMPDIR='" + home.string() +
                            "' sh -c 'echo $$; exec \"$0\" serve \"$@\" --port 0' '" + cli + "' " + args + " 2>&1";
    pipe_ = ::popen(cmd.c_str(), "r");
    if (!pipe_) throw std::runtime_error("popen failed");
    char line[4096];
    if (!std::fgets(line, sizeof line, pipe_)) throw std::runtime_error("erl2d serve printed nothing");
    pid_ = std::stoi(line);
    while (std::fgets(line, sizeof line, pipe_)) {
      first_lines_ += line;
      const std::string l = line;
      const auto at = l.find("http://127.0.0.1:");
      if (at != std::string::npos) {
        port_ = std::stoi(l.substr(at + 17));
        const auto t = l.find("?token=");
        if (t != std::string::npos) token_ = l.substr(t + 7, l.find_first_of(" \n", t) - t - 7);
        break;
      }
    }
    if (port_ <= 0) throw std::runtime_error("erl2d serve did not print its URL: " + first_lines_);
  }
  ~ServeChild() { stop(); }
  // SIGTERM, then the exit status (and whatever it printed after its URL).
  int stop() {
    if (!pipe_) return code_;
    ::kill(pid_, SIGTERM);
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe_)) rest_ += buf;
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return code_;
  }
  int port() const { return port_; }
  const std::string& token() const { return token_; }  // "" when the URL has none
  const std::string& printed() const { return first_lines_; }
  const std::string& printed_after() const { return rest_; }

 private:
  FILE* pipe_ = nullptr;
  int pid_ = 0, port_ = 0, code_ = -1;
  std::string first_lines_, rest_, token_;
};

}  // namespace erl2d::test
