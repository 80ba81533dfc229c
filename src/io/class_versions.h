#pragma once
// The class versions io writes (docs/snapshots.md). A later erl2d reads old versions by
// branching on them; this one refuses newer ones clearly.
#include <cstdint>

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
// before version 4 wrote, so they read it too. 5 appends every learner's parts
// (rl::LearnerState::parts, io/type_formats.h), with the version 4 section for any controller
// count; it is written only when a learner has parts, so PPO trials are written as before.
inline constexpr std::uint32_t kTrialSnapshotClassVersion = 5;
// LearnerState's version: 2 added the algorithm's name (version 1 states are PPO's).
inline constexpr std::uint32_t kLearnerStateClassVersion = 2;

}  // namespace erl2d::io
