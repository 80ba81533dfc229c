#pragma once
// A run or resume that ended before every trial it had to run was complete: by a signal,
// --stop-after-seconds, --stop-after or --stop-after-episodes, each with the snapshots written.
// Not an error: main() prints the message (which says how to resume) and exits 75
// (EX_TEMPFAIL, "stopped, resumable"), which a scheduler's requeue rule can test.
#include <stdexcept>
#include <string>

namespace erl2d::cli {

class Stopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace erl2d::cli
