#pragma once
// Runs the erl2d executable as a child process for the command-line tests.
#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/wait.h>

namespace erl2d::test {

// Whether this build uses AddressSanitizer (tools/run-tests' build-asan/). qemu-user cannot host
// ASan's shadow memory (the emulated erl2d is killed), so emulated runs are left out there.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

struct CliResult {
  int code = -1;       // exit code
  std::string output;  // stdout and stderr together (run_cli_stderr: stderr only)
};

// Runs a shell command and collects what it prints.
inline CliResult run_shell(const std::string& cmd) {
  CliResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// `prefix` goes before the program (environment variables, an emulator).
inline CliResult run_cli(const std::string& args, const std::string& prefix = "") {
  return run_shell("cd '" ERL2D_SOURCE_DIR "' && " + prefix + " '" ERL2D_CLI "' " + args + " 2>&1");
}

// The same, collecting only what the program writes to stderr (stdout is discarded).
inline CliResult run_cli_stderr(const std::string& args) {
  return run_shell("cd '" ERL2D_SOURCE_DIR "' && '" ERL2D_CLI "' " + args + " 2>&1 >/dev/null");
}

// The value of "key": "..." or "key": number in a one-line JSON object (test use only).
inline std::string json_field(const std::string& json, const std::string& key) {
  const std::string k = "\"" + key + "\": ";
  const auto at = json.find(k);
  if (at == std::string::npos) return "";
  auto begin = at + k.size();
  if (json[begin] == '"') {
    ++begin;
    return json.substr(begin, json.find('"', begin) - begin);
  }
  return json.substr(begin, json.find_first_of(",}", begin) - begin);
}

}  // namespace erl2d::test
