#pragma once
// Wall-clock instants as erl2d's files write them (timing.csv, liveness.json): ISO 8601 UTC to
// the second. Never on a simulated or trained path: these times are in no hash and no golden.
#include <cstdint>
#include <ctime>
#include <string>

namespace erl2d {

// "2026-12-25T03:46:54Z".
std::string utc_text(std::time_t t);

// Milliseconds since 1970-01-01 UTC, now (the system clock).
std::int64_t unix_ms_now();

}  // namespace erl2d
