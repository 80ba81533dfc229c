#pragma once
// Runs the erl2d executable as a child process for the command-line tests.
#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/wait.h>

namespace erl2d::test {

struct CliResult {
  int code = -1;       // exit code
  std::string output;  // stdout and stderr together
};

// `prefix` goes before the program (environment variables, an emulator).
inline CliResult run_cli(const std::string& args, const std::string& prefix = "") {
  const std::string cmd = "cd '" ERL2D_SOURCE_DIR "' && " + prefix + " '" ERL2D_CLI "' " + args + " 2>&1";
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
