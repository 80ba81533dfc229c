#pragma once
// A trial folder's snapshot files: DIR/snapshot.bin (the newest) and DIR/snapshot.prev.bin (the
// one before), replaced crash-safely so that a kill at any moment leaves at least one good
// snapshot (docs/snapshots.md).
#include <string>

#include "io/snapshot_format.h"
#include "io/trial_snapshot.h"

namespace erl2d::io {

inline constexpr const char* kSnapshotFile = "snapshot.bin";           // the newest snapshot
inline constexpr const char* kPreviousSnapshotFile = "snapshot.prev.bin";  // the one before it
inline constexpr const char* kSnapshotTempFile = "snapshot.bin.tmp";   // a snapshot being written

std::string snapshot_path(const std::string& dir);           // DIR/snapshot.bin
std::string previous_snapshot_path(const std::string& dir);  // DIR/snapshot.prev.bin

// Writes DIR/snapshot.bin.tmp and fsyncs it, renames snapshot.bin (if any) to
// snapshot.prev.bin, renames the temporary to snapshot.bin, fsyncing the folder after each
// rename. RuntimeError naming the path and the OS error on failure; the last good snapshot is
// then still on disk (restored to snapshot.bin where the second rename failed).
void save_snapshot(const std::string& dir, const TrialSnapshot& s);

// Writes one snapshot to `path` atomically (temporary file, fsync, rename): a trial's history
// (snapshots/gen_GGG.bin). RuntimeError naming the path on failure.
void write_snapshot_file(const std::string& path, const TrialSnapshot& s);

// A snapshot read back, with what its header says and where it came from.
struct LoadedSnapshot {
  TrialSnapshot snapshot;  // the state
  SnapshotInfo info;       // its header (compare info.fingerprint with build_fingerprint() to warn)
  std::string path;        // the file it was read from
  std::string warning;     // non-empty when snapshot.bin was bad and snapshot.prev.bin was used: why
};

// Reads and verifies one snapshot file (at most kMaxSnapshotFileBytes). InputError naming the
// file and what is wrong.
LoadedSnapshot read_snapshot_file(const std::string& path);

// The newest good snapshot of DIR: snapshot.bin, or snapshot.prev.bin (with a warning) when
// snapshot.bin is missing or bad. InputError naming both files when neither is good.
LoadedSnapshot load_latest_snapshot(const std::string& dir);

// Whether DIR holds a snapshot file (good or not): `run` refuses such a folder.
bool has_snapshot(const std::string& dir);

}  // namespace erl2d::io
