#pragma once
// A snapshot file's bytes: a fixed header, then the payload (snapshot_payload.h).
//
//   magic "ERL2DSNP" | format version u32 | erl2d version (u32 length + bytes) |
//   build fingerprint (u32 length + bytes) | config hash u64 | payload length u64 |
//   payload checksum u64 | header checksum u64 | payload
//
// All integers little-endian; both checksums FNV-1a 64 (erl2d::Hasher). The header is verified
// completely before the payload is read (docs/snapshots.md).
#include <cstdint>
#include <string>
#include <string_view>

#include "io/trial_snapshot.h"

namespace erl2d::io {

inline constexpr std::string_view kSnapshotMagic = "ERL2DSNP";
inline constexpr std::uint32_t kSnapshotFormatVersion = 1;  // layout of header and payload; bump on any change

// What a snapshot's header says about the file and the build that wrote it.
struct SnapshotInfo {
  std::uint32_t format_version = 0;    // layout version of the file
  std::string erl2d_version;           // erl2d version of the writer (build::kVersion)
  std::string fingerprint;             // build_fingerprint() of the writer; differing is allowed (warn)
  std::uint64_t config_hash = 0;       // exp::config_hash of the snapshot's config
  std::uint64_t payload_bytes = 0;     // payload length
  std::uint64_t payload_checksum = 0;  // FNV-1a 64 of the payload bytes
  std::size_t header_bytes = 0;        // offset of the payload in the file
};

// This build's compiler and flags ("GNU 13.2.0; -O3 -DNDEBUG ..."): results of two builds
// with the same fingerprint are comparable bit for bit.
std::string build_fingerprint();

// The whole file: header (this build's version and fingerprint) and payload.
std::string encode_snapshot(const TrialSnapshot& s);

// Verifies the header (magic, format version, lengths, both checksums) and returns it.
// InputError "SOURCE: ..." saying what is wrong: empty, truncated, wrong magic, a newer format,
// damaged bytes.
SnapshotInfo read_snapshot_header(std::string_view bytes, const std::string& source);

// Verifies the header, then reads the payload. A fingerprint different from this build's is
// not an error: it is returned in *info (when given) for the caller to warn about.
TrialSnapshot decode_snapshot(std::string_view bytes, const std::string& source, SnapshotInfo* info = nullptr);

// Header (this build's) + payload: how encode_snapshot frames its payload; tools and tests use
// it to frame payloads they made themselves.
std::string frame_payload(std::string_view payload, std::uint64_t config_hash);

}  // namespace erl2d::io
