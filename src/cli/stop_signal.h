#pragma once
// SIGINT and SIGTERM ask a run to stop: every individual being evaluated finishes its current
// episode, the snapshot is written, the command says how to resume and exits 0. A second signal ends the process at once.
#include <atomic>

namespace erl2d::cli {

// Installs the handlers (once) and returns the flag they set.
const std::atomic<bool>& install_stop_signal_handlers();

}  // namespace erl2d::cli
