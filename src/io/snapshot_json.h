#pragma once
// A snapshot as JSON for people (`erl2d inspect`): header, counters and one entry per
// individual with sizes and hashes; weight arrays are summarised, never dumped. Numbers are
// written exactly (shortest round-trip form), hashes and raw float bits in hex.
#include <string>

#include "io/snapshot_format.h"
#include "io/trial_snapshot.h"

namespace erl2d::io {

// The JSON text (ends in a newline). The "header" object is included when info is given.
std::string snapshot_to_json(const TrialSnapshot& s, const SnapshotInfo* info = nullptr);

}  // namespace erl2d::io
