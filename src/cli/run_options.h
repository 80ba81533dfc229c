#pragma once
// What `run` and `resume` share on the command line: the stop options, the command that
// resumes a stopped run, and the Stopped they end with. The run itself is exp's (exp/run.h).
#include <CLI/CLI.hpp>

#include <string>

#include "exp/stop_signal.h"

namespace erl2d::cli {

// --stop-after, --stop-after-episodes and --stop-after-seconds.
void add_stop_options(CLI::App& sub, exp::StopAfter& stop);

// `erl2d resume DIR`, with `--threads N` when the user gave --threads: the command a stopped
// run or resume prints (DIR quoted for the shell when it needs to be). mpi_ranks > 0: as an MPI
// job of that many ranks (`mpirun -n 3 erl2d resume DIR --mpi`).
std::string resume_command(const std::string& dir, int threads, bool threads_given, int mpi_ranks = 0);

// The cli::Stopped that run and resume throw when `complete` of their `total` trials are
// complete and the others stopped or were never reached.
[[noreturn]] void throw_stopped(int complete, int total, const std::string& command);

}  // namespace erl2d::cli
