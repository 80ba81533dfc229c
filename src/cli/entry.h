#pragma once
// The erl2d command line as a function: main() (cli/main.cpp) and the Python module's
// `python3 -m erl2d` / erl2d.main (src/python) run the same subcommand table.
namespace erl2d::cli {

// Parses argv as `erl2d ...` and runs the subcommand; returns its exit code. --help and
// --version print and return 0. A usage error prints CLI11's message and returns 2. Every other
// error propagates: InputError, RuntimeError, cli::Stopped (cli/stopped.h), ...
int run_command_line(int argc, const char* const* argv);

// What main() does: run_command_line with every error printed as `erl2d: error: MESSAGE` and
// mapped to the exit code (2 bad input or usage, 1 runtime failure, 75 stopped and resumable).
int main_entry(int argc, const char* const* argv);

}  // namespace erl2d::cli
