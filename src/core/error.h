#pragma once
// Errors carried to the CLI, which alone turns them into exit codes (2 = bad input, 1 = runtime).
#include <stdexcept>
#include <string>

namespace erl2d {

// Bad input: a file, a config key or a command-line value is wrong. Exit code 2.
// The message already names where (FILE:LINE: or the config key) and what to do.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure while running on good input (I/O failure, numerical fault that stops a run). Exit 1.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "FILE:LINE: message" (or "FILE: message" when line is 0), the one format for located errors.
std::string located(const std::string& file, int line, const std::string& message);

// Throws InputError("config key KEY: WHAT") unless ok: the one check of every *Params validate().
void require_config(bool ok, const char* key, const std::string& what);

}  // namespace erl2d
