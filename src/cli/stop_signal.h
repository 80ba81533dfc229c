#pragma once
// SIGINT and SIGTERM ask a run to stop: every individual being evaluated finishes its current
// episode, the snapshots are written, trials not started yet stay so, the command prints how to
// resume the whole run and exits 75 (cli/stopped.h). A second signal ends the process at once.
#include <atomic>

namespace erl2d::cli {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& install_stop_signal_handlers();

}  // namespace erl2d::cli
