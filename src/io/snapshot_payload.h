#pragma once
// The payload of a snapshot file: a TrialSnapshot in cereal's portable binary archive
// (little-endian on every host), every class versioned. The header around it is in
// snapshot_format.h; docs/snapshots.md gives the byte layout.
#include <cstdint>
#include <string>
#include <string_view>

#include "io/class_versions.h"
#include "io/trial_snapshot.h"

namespace erl2d::io {

// The payload bytes; the same snapshot always gives the same bytes. std::invalid_argument when
// the learners are not in strictly ascending id order (a snapshot must have one order only).
std::string encode_payload(const TrialSnapshot& s);

// Reads a payload. Every length is checked against io/snapshot_limits.h and against the bytes
// that remain before anything is allocated. InputError "SOURCE: ..." on any problem: corrupt
// data, a class version newer than this build knows, bytes left over. `migrated` (when given)
// says whether a class was at a version this build no longer writes: then encode_payload gives
// today's bytes for the same state, otherwise exactly `payload` again.
TrialSnapshot decode_payload(std::string_view payload, const std::string& source, bool* migrated = nullptr);

}  // namespace erl2d::io
