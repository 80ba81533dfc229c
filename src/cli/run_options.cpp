#include "cli/run_options.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <string_view>

#include "cli/decimal_option.h"
#include "cli/stopped.h"

namespace erl2d::cli {

void add_stop_options(CLI::App& sub, exp::StopAfter& stop) {
  add_decimal_option(sub, "--stop-after", stop.generations,
                     "Stop each trial after this many generations of this invocation, snapshot written; exit 75 "
                     "unless every trial is then complete (0 = run on)",
                     0, exp::StopAfter::kMaxGenerations);
  add_decimal_option(sub, "--stop-after-episodes", stop.episodes,
                     "Stop each trial once this many of its episodes of this invocation are done, inside a generation "
                     "if need be, snapshot written; exit 75 unless every trial is then complete (0 = run on)",
                     0, exp::StopAfter::kMaxEpisodes);
  add_decimal_option(sub, "--stop-after-seconds", stop.seconds,
                     "Stop every trial at the first episode boundary after this many seconds of this invocation, "
                     "snapshots written, exit 75 (time-limited jobs: leave time for the longest episode; 0 = run on)",
                     0, exp::StopAfter::kMaxSeconds);
}

std::string resume_command(const std::string& dir, int threads, bool threads_given, int mpi_ranks) {
  const bool plain = !dir.empty() && std::all_of(dir.begin(), dir.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("/._-+,:=@%").find(c) != std::string_view::npos;
  });
  std::string quoted = "'";  // for the shell: a quote inside becomes '\''
  for (char c : dir) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  return fmt::format("{}erl2d resume {}{}{}", mpi_ranks > 0 ? fmt::format("mpirun -n {} ", mpi_ranks) : "",
                     plain ? dir : quoted, mpi_ranks > 0 ? " --mpi" : "",
                     threads_given ? fmt::format(" --threads {}", threads) : "");
}

void throw_stopped(int complete, int total, const std::string& command) {
  throw Stopped(fmt::format("{} of {} trial(s) complete, the others resumable from their snapshots (or not started "
                            "yet); continue the whole run with:\n  {}",
                            complete, total, command));
}

}  // namespace erl2d::cli
