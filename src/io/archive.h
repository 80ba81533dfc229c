#pragma once
// The checked archive every io encoding is written with (private to io): cereal's portable
// binary archive, little-endian on every host, and readers that check every count and length
// against io/snapshot_limits.h and against the bytes that remain before anything is allocated.
// A reading archive carries its LoadContext (where messages point, the tree counts), so a load
// needs no global or thread-local state:
//
//   ByteView bytes(payload);  LoadContext context{&source, &bytes};  std::istream in(&bytes);
//   ReadingArchive ar(context, in);  ...  corrupt(ar, "what is wrong") names SOURCE.
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <streambuf>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <cereal/archives/portable_binary.hpp>
#include <cereal/cereal.hpp>

#include "core/error.h"
#include "io/class_versions.h"
#include "io/snapshot_limits.h"
#include "runfolder/column.h"
#include "runfolder/csv_table.h"

namespace erl2d::io {

using OutArchive = cereal::PortableBinaryOutputArchive;
using InArchive = cereal::PortableBinaryInputArchive;

// An input stream buffer over bytes already in memory, which knows how many bytes remain (the
// bound every length read is checked against).
class ByteView : public std::streambuf {
 public:
  explicit ByteView(std::string_view bytes) {
    char* p = const_cast<char*>(bytes.data());  // read only: no put area is set
    setg(p, p, p + bytes.size());
  }
  std::uint64_t remaining() const { return static_cast<std::uint64_t>(egptr() - gptr()); }
};

// What the loaders need beyond the archive: where messages point, and the running tree counts.
struct LoadContext {
  const std::string* source = nullptr;  // names the file in messages
  const ByteView* bytes = nullptr;      // the bytes being read
  int depth = 0;                        // nesting of the body being read
  std::uint64_t bodies = 0;             // bodies of the current morphology so far
  const char* kind = "snapshot";        // what is being read, for messages ("snapshot", "value")
  bool migrated = false;                // a class was read at a version this build no longer writes
};

// An InArchive with its LoadContext. Every archive io reads with is one; the load functions take
// it as the InArchive cereal passes them, and context() finds the context again.
class ReadingArchive : public InArchive {
 public:
  ReadingArchive(LoadContext& context, std::istream& in) : InArchive(in), context_(context) {}
  LoadContext& context() { return context_; }

 private:
  LoadContext& context_;
};

LoadContext& context(InArchive& ar);  // the context of the ReadingArchive `ar` is

// InputError "SOURCE: corrupt KIND: WHAT".
[[noreturn]] void corrupt(InArchive& ar, const std::string& what);

std::uint64_t remaining(InArchive& ar);  // bytes not yet read

// Refuses a class version newer than `newest` (written by a newer erl2d) or 0. A version this
// build no longer writes (below `oldest_written`, by default `newest`) marks the load as a
// migration (LoadContext::migrated): the state re-encodes in today's versions, not to its bytes.
void check_version(InArchive& ar, std::uint32_t version, const char* type,
                   std::uint32_t newest = kPayloadClassVersion, std::uint32_t oldest_written = 0);

template <class T>
T get(InArchive& ar) {
  T v;
  ar(v);
  return v;
}

void put_int(OutArchive& ar, int v);  // as a 32-bit integer
int get_int(InArchive& ar);
void put_bool(OutArchive& ar, bool v);  // one byte, 0 or 1
bool get_bool(InArchive& ar, const char* what);

// A count of elements that each take at least min_bytes of payload: checked against the cap
// and against what remains, so the caller may allocate it.
std::uint64_t get_count(InArchive& ar, const char* what, std::uint64_t max_count, std::uint64_t min_bytes);
// A string's length: the same checks, in bytes.
std::uint64_t get_length(InArchive& ar, const char* what);

void put_string(OutArchive& ar, const std::string& s);  // u64 length + bytes
std::string get_string(InArchive& ar, const char* what);
void put_doubles(OutArchive& ar, const std::vector<double>& v);  // u64 count + raw bits
std::vector<double> get_doubles(InArchive& ar, const char* what);

// Vectors of classes: a count, then each element through cereal (versioned).
template <class T>
void put_vector(OutArchive& ar, const std::vector<T>& v) {
  ar(static_cast<std::uint64_t>(v.size()));
  for (const T& e : v) ar(e);
}
// Grows element by element as they are read, so memory follows the bytes actually consumed.
template <class T>
void get_vector(InArchive& ar, std::vector<T>& v, const char* what, std::uint64_t max_count, std::uint64_t min_bytes) {
  const std::uint64_t n = get_count(ar, what, max_count, min_bytes);
  v.clear();
  v.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 64)));
  for (std::uint64_t i = 0; i < n; ++i) {
    v.emplace_back();
    ar(v.back());
  }
}

// Eigen matrices and vectors: rows, cols (u64 each), then the coefficients' raw bits in
// column-major order.
template <class M>
void put_matrix(OutArchive& ar, const M& m) {
  using Scalar = typename M::Scalar;
  ar(static_cast<std::uint64_t>(m.rows()), static_cast<std::uint64_t>(m.cols()));
  ar(cereal::binary_data(m.data(), static_cast<std::size_t>(m.size()) * sizeof(Scalar)));
}
template <class M>
void get_matrix(InArchive& ar, M& m, const char* what) {
  using Scalar = typename M::Scalar;
  const auto rows = get<std::uint64_t>(ar), cols = get<std::uint64_t>(ar);
  if (rows > kMaxMatrixDim || cols > kMaxMatrixDim)
    corrupt(ar, fmt::format("{} is {} x {}, over the limit of {} per dimension", what, rows, cols, kMaxMatrixDim));
  if (M::ColsAtCompileTime == 1 && cols != 1)
    corrupt(ar, fmt::format("{} is {} x {}, not a column vector", what, rows, cols));
  if (rows * cols > remaining(ar) / sizeof(Scalar))
    corrupt(ar, fmt::format("{} is {} x {}, but only {} payload bytes remain", what, rows, cols, remaining(ar)));
  m.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  ar(cereal::binary_data(m.data(), static_cast<std::size_t>(m.size()) * sizeof(Scalar)));
}

// Minimum payload bytes of one element, for the count checks (smaller than the true sizes).
inline constexpr std::uint64_t kMinGeomBytes = 64, kMinMotorBytes = 24, kMinBodyBytes = 32,
                               kMinIndividualBytes = 64, kMinLayerBytes = 32, kMinLearnerBytes = 64,
                               kMinEpisodeBytes = 36, kMinEpisodeListBytes = 8, kMinGenerationRowBytes = 60,
                               kMinEpisodeRowBytes = 36, kMinFailureRowBytes = 24, kMinControllerLearnerBytes = 68,
                               kMinControllerRowBytes = 44;

// A results row, column by column in the order of its column list (runfolder/*_row.h). A
// column a later row version added is read only from files of that version on.
template <class Row>
void save_row(OutArchive& ar, const Row& r) {
  visit_columns(r, [&](const runfolder::Column&, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, int>) put_int(ar, v);
    else if constexpr (std::is_same_v<T, std::string>) put_string(ar, v);
    else ar(v);
  });
}
template <class Row>
void load_row(InArchive& ar, Row& r, std::uint32_t version, const char* type, std::uint32_t newest) {
  check_version(ar, version, type, newest);
  visit_columns(r, [&](const runfolder::Column& c, auto& v) {
    using T = std::decay_t<decltype(v)>;
    if (static_cast<std::uint32_t>(c.since) > version) return;
    if constexpr (std::is_same_v<T, int>) v = get_int(ar);
    else if constexpr (std::is_same_v<T, std::string>) v = get_string(ar, "a results cell");
    else ar(v);
  });
}

// The rows of a CSV file as snapshots before version 3 held it (the file's text; empty for a
// file the snapshot did not hold yet). Read as leniently as those builds wrote: infinities pass
// (they did not refuse them yet).
template <class Row>
std::vector<Row> rows_of_text(InArchive& ar, const std::string& text, const char* file) {
  if (text.empty()) return {};
  try {
    return runfolder::parse_table<Row>(text, file, /*infinities=*/true).rows;
  } catch (const InputError& e) {
    corrupt(ar, fmt::format("the text of {} it holds: {}", file, e.what()));
  }
}

// One level of a body tree being read: refuses a tree deeper than kMaxTreeDepth, and restores
// the enclosing depth when the body's load ends (normally or by exception).
class DepthGuard {
 public:
  explicit DepthGuard(InArchive& ar);
  ~DepthGuard();
  DepthGuard(const DepthGuard&) = delete;
  DepthGuard& operator=(const DepthGuard&) = delete;

 private:
  LoadContext& context_;
};

}  // namespace erl2d::io
