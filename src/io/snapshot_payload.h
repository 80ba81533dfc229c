#pragma once
// The payload of a snapshot file: a TrialSnapshot in cereal's portable binary archive
// (little-endian on every host), every class versioned. The header around it is in
// snapshot_format.h; docs/snapshots.md gives the byte layout.
#include <cstdint>
#include <string>
#include <string_view>

#include "io/trial_snapshot.h"

namespace erl2d::io {

// Version written for every serialised class but TrialSnapshot; a file stating a larger one is
// refused.
inline constexpr std::uint32_t kPayloadClassVersion = 1;
// TrialSnapshot's version: 2 added episodes.csv and the generation in progress (snapshots inside a
// generation); 3 holds the results as rows (runfolder's row structs) instead of the CSV files'
// text, so the output format is no longer part of the checkpoint format. Versions 1 and 2 are
// still read: their CSV text is parsed into rows (the rows write back to the same text). 4
// appends several controllers per body (their count, learners and controllers.csv rows); a
// trial with one controller per body is still written as version 3, byte for byte what builds
// before version 4 wrote, so they read it too.
inline constexpr std::uint32_t kTrialSnapshotClassVersion = 4;
// LearnerState's version: 2 added the algorithm's name (version 1 states are PPO's).
inline constexpr std::uint32_t kLearnerStateClassVersion = 2;

// The payload bytes; the same snapshot always gives the same bytes. std::invalid_argument when
// the learners are not in strictly ascending id order (a snapshot must have one order only).
std::string encode_payload(const TrialSnapshot& s);

// Reads a payload. Every length is checked against io/snapshot_limits.h and against the bytes
// that remain before anything is allocated. InputError "SOURCE: ..." on any problem: corrupt
// data, a class version newer than this build knows, bytes left over.
TrialSnapshot decode_payload(std::string_view payload, const std::string& source);

}  // namespace erl2d::io
