#pragma once
// Caps on every length a snapshot file states. Each is checked before anything is allocated,
// so a corrupt or hostile file is refused with a message instead of exhausting memory.
#include <cstddef>
#include <cstdint>

namespace erl2d::io {

inline constexpr std::uint64_t kMaxSnapshotFileBytes = 256ull << 20;  // largest snapshot file read
inline constexpr std::uint64_t kMaxStringBytes = 64ull << 20;         // any string (config, CSV, names)
inline constexpr std::uint64_t kMaxVectorCount = 1ull << 24;          // elements of any vector
inline constexpr std::uint64_t kMaxMatrixDim = 1ull << 16;            // rows or columns of a weight matrix
// Nesting of a body tree. A tree is never deeper than its body count, and morph.max_segments is at
// most 256; 1024 keeps the recursive readers (here and in morph) inside an 8 MiB stack even under
// AddressSanitizer, which 4096 levels overflow.
inline constexpr int kMaxTreeDepth = 1024;
inline constexpr std::uint64_t kMaxBodies = 1ull << 16;               // bodies in one morphology
inline constexpr std::uint32_t kMaxHeaderStringBytes = 4096;          // erl2d version, fingerprint
// A learner's own parts (rl::LearnerState::parts): at most this many arrays, each named in at
// most kMaxPartNameBytes; each array's length is bounded by kMaxVectorCount and the file's size.
inline constexpr std::uint64_t kMaxLearnerParts = 64;
inline constexpr std::size_t kMaxPartNameBytes = 64;

}  // namespace erl2d::io
