#include "io/snapshot_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <optional>

#include "core/error.h"
#include "core/file_io.h"
#include "io/snapshot_limits.h"

namespace erl2d::io {
namespace {

std::string in_dir(const std::string& dir, const char* name) { return (std::filesystem::path(dir) / name).string(); }

bool is_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

// One file's load: the snapshot, or why it could not be used.
struct Attempt {
  std::optional<LoadedSnapshot> loaded;  // set when the file is good
  std::string error;                     // otherwise the InputError's message
};

Attempt attempt(const std::string& path) {
  try {
    return {read_snapshot_file(path), {}};
  } catch (const InputError& e) {
    return {std::nullopt, e.what()};
  }
}

}  // namespace

std::string snapshot_path(const std::string& dir) { return in_dir(dir, kSnapshotFile); }
std::string previous_snapshot_path(const std::string& dir) { return in_dir(dir, kPreviousSnapshotFile); }

void save_snapshot(const std::string& dir, const TrialSnapshot& s) {
  const std::string current = snapshot_path(dir), previous = previous_snapshot_path(dir),
                    temp = in_dir(dir, kSnapshotTempFile);
  auto fail = [&](const std::string& why) {
    throw RuntimeError(fmt::format("{}: cannot save the snapshot: {}; the last good snapshot is intact", current, why));
  };
  const std::string bytes = encode_snapshot(s);
  if (bytes.size() > kMaxSnapshotFileBytes)  // it could not be read back
    fail(fmt::format("it is {} bytes, over the limit of {} bytes a snapshot may have", bytes.size(),
                     kMaxSnapshotFileBytes));
  // Steps: write and fsync the temporary; move snapshot.bin to snapshot.prev.bin; rename the
  // temporary to snapshot.bin; the folder fsynced after each rename (docs/snapshots.md).
  write_file_atomically(current, bytes,
                        {.temp = temp, .keep_previous = previous, .intact = "the last good snapshot is intact"});
}

void write_snapshot_file(const std::string& path, const TrialSnapshot& s) {
  write_file_atomically(path, encode_snapshot(s));
}

LoadedSnapshot read_snapshot_file(const std::string& path) {
  const std::string bytes = read_file(path, kMaxSnapshotFileBytes, "snapshot",
                                    "the limit is fixed (io/snapshot_limits.h); erl2d never writes a larger one");
  LoadedSnapshot l;
  l.snapshot = decode_snapshot(bytes, path, &l.info);
  l.path = path;
  return l;
}

LoadedSnapshot load_latest_snapshot(const std::string& dir) {
  const std::string current = snapshot_path(dir), previous = previous_snapshot_path(dir);
  if (!is_file(current) && !is_file(previous))
    throw InputError(fmt::format("{}: no snapshot here (neither {} nor {} exists)", dir, kSnapshotFile,
                                 kPreviousSnapshotFile));
  Attempt newest = attempt(current);
  if (newest.loaded) return std::move(*newest.loaded);
  Attempt older = attempt(previous);
  if (!older.loaded)
    throw InputError(fmt::format("{}: no usable snapshot: {}; and {}", dir, newest.error, older.error));
  older.loaded->warning = fmt::format("{}; resuming from the previous snapshot {} instead", newest.error, previous);
  return std::move(*older.loaded);
}

bool has_snapshot(const std::string& dir) {
  return is_file(snapshot_path(dir)) || is_file(previous_snapshot_path(dir));
}

}  // namespace erl2d::io
