#pragma once
// trial_KK/liveness.json: which process runs the trial and when it last said so, so that a page
// over the folder (erl2d serve) tells "running" from "killed". exp rewrites it atomically every
// few seconds while the trial runs (exp/liveness_beat.h), removes it when the trial ends or stops
// cleanly, and leaves it with "failed" set when the trial ended on an error. A process killed
// without a word leaves it as it was: its heartbeat grows old.
//
//   {"format": "erl2d liveness", "version": 1, "host": "node3", "pid": 4711,
//    "started_utc": "2026-12-25T10:00:00Z", "heartbeat_utc": "2026-12-25T10:03:12Z",
//    "heartbeat_unix_ms": 1798192992000, "interval_s": 2, "failed": ""}
//
// Like timing.csv it differs between any two runs: goldens and byte-identity checks leave it out.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace erl2d::runfolder {

inline constexpr const char* kLivenessFile = "liveness.json";

struct Liveness {
  std::string host;                // the machine's host name (gethostname)
  std::int64_t pid = 0;            // the process on that host (> 0)
  std::string started_utc;         // when the process began the trial, ISO 8601 UTC
  std::string heartbeat_utc;       // the last rewrite, ISO 8601 UTC (for people)
  std::int64_t heartbeat_unix_ms = 0;  // the same instant, milliseconds since 1970 (for the staleness rule)
  double interval_s = 2;           // seconds between rewrites (> 0)
  std::string failed;              // the trial's error when it ended on one; "" while it runs
};

// A record whose heartbeat is older than this many intervals belongs to a process that no longer
// runs the trial (killed, its machine gone, or cut off from the folder).
inline constexpr double kStaleIntervals = 5;

// This machine's host name as a record names it (gethostname; "unknown" when there is none).
std::string this_host();

// True when `l`, read at `now_unix_ms`, is older than kStaleIntervals intervals.
bool heartbeat_stale(const Liveness& l, std::int64_t now_unix_ms);

// The file's text (one key per line, then a line break).
std::string liveness_json(const Liveness& l);

// The checks of a record's text (`path` named in messages): InputError "FILE:LINE: ..." naming the
// missing or wrong key.
Liveness parse_liveness(std::string_view text, const std::string& path);

// TRIAL_DIR/liveness.json when it exists (nullopt when not), read and checked as parse_liveness.
std::optional<Liveness> read_liveness(const std::string& trial_dir);

}  // namespace erl2d::runfolder
