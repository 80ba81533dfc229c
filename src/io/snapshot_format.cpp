#include "io/snapshot_format.h"

#include <fmt/format.h>

#include "core/build_info.h"
#include "core/error.h"
#include "core/hash.h"
#include "io/snapshot_limits.h"
#include "io/snapshot_payload.h"

namespace erl2d::io {
namespace {

std::uint64_t checksum(std::string_view bytes) {
  Hasher h;
  h.bytes(bytes.data(), bytes.size());
  return h.value();
}

// Little-endian integers, whatever the host.
template <class T>
void put_le(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

void put_header_string(std::string& out, std::string_view s) {
  put_le(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}

// Reads the header front to back; every read is bounds-checked and names what was missing.
class HeaderReader {
 public:
  HeaderReader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", source_, what)); }

  template <class T>
  T le(const char* what) {
    need(sizeof(T), what);
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<T>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
    pos_ += sizeof(T);
    return v;
  }

  std::string str(const char* what) {
    const auto n = le<std::uint32_t>(what);
    if (n > kMaxHeaderStringBytes)
      fail(fmt::format("corrupt snapshot header: the {} is {} bytes long, over the limit of {}", what, n,
                       kMaxHeaderStringBytes));
    need(n, what);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }

  std::size_t pos() const { return pos_; }

 private:
  void need(std::size_t n, const char* what) const {
    if (bytes_.size() - pos_ < n)
      fail(fmt::format("truncated snapshot: the file ends ({} bytes) inside the header's {}", bytes_.size(), what));
  }

  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string build_fingerprint() { return fmt::format("{}; {}", build::kCompiler, build::kFlags); }

std::string frame_payload(std::string_view payload, std::uint64_t config_hash) {
  std::string out(kSnapshotMagic);
  put_le(out, kSnapshotFormatVersion);
  put_header_string(out, build::kVersion);
  put_header_string(out, build_fingerprint());
  put_le(out, config_hash);
  put_le(out, static_cast<std::uint64_t>(payload.size()));
  put_le(out, checksum(payload));
  put_le(out, checksum(out));
  out.append(payload);
  return out;
}

std::string encode_snapshot(const TrialSnapshot& s) { return frame_payload(encode_payload(s), s.config_hash); }

SnapshotInfo read_snapshot_header(std::string_view bytes, const std::string& source) {
  HeaderReader r(bytes, source);
  if (bytes.empty()) r.fail("empty snapshot file (0 bytes): not an erl2d snapshot");
  if (bytes.size() < kSnapshotMagic.size() && kSnapshotMagic.starts_with(bytes))
    r.fail(fmt::format("truncated snapshot: the file holds only {} bytes", bytes.size()));
  if (bytes.substr(0, kSnapshotMagic.size()) != kSnapshotMagic)
    r.fail(fmt::format("not an erl2d snapshot: the file does not start with \"{}\"", kSnapshotMagic));
  r.le<std::uint64_t>("magic");
  SnapshotInfo info;
  info.format_version = r.le<std::uint32_t>("format version");
  if (info.format_version > kSnapshotFormatVersion)
    r.fail(fmt::format("this snapshot was written by a newer erl2d (snapshot format {}, this build reads up to "
                       "format {}); use that erl2d or a newer one to resume it",
                       info.format_version, kSnapshotFormatVersion));
  if (info.format_version == 0) r.fail("corrupt snapshot header: format version 0 does not exist");
  info.erl2d_version = r.str("erl2d version");
  info.fingerprint = r.str("build fingerprint");
  info.config_hash = r.le<std::uint64_t>("config hash");
  info.payload_bytes = r.le<std::uint64_t>("payload length");
  info.payload_checksum = r.le<std::uint64_t>("payload checksum");
  const std::size_t checked = r.pos();
  const auto header_checksum = r.le<std::uint64_t>("header checksum");
  if (header_checksum != checksum(bytes.substr(0, checked)))
    r.fail("corrupt snapshot: the header checksum does not match (the header is damaged)");
  info.header_bytes = r.pos();
  const std::uint64_t have = bytes.size() - info.header_bytes;
  if (have < info.payload_bytes)
    r.fail(fmt::format("truncated snapshot: the header promises {} payload bytes, the file holds {}",
                       info.payload_bytes, have));
  if (have > info.payload_bytes)
    r.fail(fmt::format("corrupt snapshot: {} bytes follow the {}-byte payload", have - info.payload_bytes,
                       info.payload_bytes));
  const std::uint64_t actual = checksum(bytes.substr(info.header_bytes));
  if (actual != info.payload_checksum)
    r.fail(fmt::format("corrupt snapshot: the payload checksum is {}, the header says {} (the file is damaged)",
                       hex64(actual), hex64(info.payload_checksum)));
  return info;
}

TrialSnapshot decode_snapshot(std::string_view bytes, const std::string& source, SnapshotInfo* info) {
  SnapshotInfo header = read_snapshot_header(bytes, source);
  TrialSnapshot s = decode_payload(bytes.substr(header.header_bytes), source);
  if (s.config_hash != header.config_hash)
    throw InputError(fmt::format("{}: corrupt snapshot: the header's config hash {} differs from the payload's {}",
                                 source, hex64(header.config_hash), hex64(s.config_hash)));
  if (info) *info = std::move(header);
  return s;
}

}  // namespace erl2d::io
