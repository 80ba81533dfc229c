#pragma once
// Runs the erl2d executable as a child process for the command-line tests.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>
#include <sys/wait.h>

#include "core/error.h"
#include "core/json.h"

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

// The other machines the determinism checks stand in for: glibc's hwcaps mask (glibc and its libm
// then pick the baseline code paths a pre-AVX2 machine would), and a 2008 CPU without AVX under
// Debian's qemu-user. Each is a prefix for run_cli.
inline const std::string kHwcapsMask = "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX,-FMA4";
inline const std::string kNehalem = "qemu-x86_64 -cpu Nehalem";

// Whether qemu-x86_64 (Debian's qemu-user) is installed.
inline bool have_qemu() { return std::system("command -v qemu-x86_64 >/dev/null 2>&1") == 0; }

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

// The value of "key" in the first line of `output` that is a JSON object: a string's text, any
// other value as JSON ("" when there is no such line or key).
inline std::string json_field(const std::string& output, const std::string& key) {
  std::size_t begin = 0;
  while (begin < output.size()) {
    const std::size_t end = std::min(output.find('\n', begin), output.size());
    if (output[begin] == '{') {
      try {
        const erl2d::Json j = erl2d::parse_json(std::string_view(output).substr(begin, end - begin), "output").value;
        if (!j.is_object() || !j.contains(key)) return "";
        return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
      } catch (const erl2d::InputError&) {
      }
    }
    begin = end + 1;
  }
  return "";
}

}  // namespace erl2d::test
