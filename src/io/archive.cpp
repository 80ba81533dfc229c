#include "io/archive.h"

#include <stdexcept>

namespace erl2d::io {

LoadContext& context(InArchive& ar) {
  auto* reading = dynamic_cast<ReadingArchive*>(&ar);
  if (reading == nullptr) throw std::logic_error("io: an archive read without its LoadContext (use ReadingArchive)");
  return reading->context();
}

void corrupt(InArchive& ar, const std::string& what) {
  const LoadContext& c = context(ar);
  throw InputError(fmt::format("{}: corrupt {}: {}", *c.source, c.kind, what));
}

std::uint64_t remaining(InArchive& ar) { return context(ar).bytes->remaining(); }

void check_version(InArchive& ar, std::uint32_t version, const char* type, std::uint32_t newest,
                   std::uint32_t oldest_written) {
  if (version > newest)
    throw InputError(fmt::format(
        "{}: this snapshot was written by a newer erl2d ({} is at version {}, this build reads up to version {}); "
        "use that erl2d or a newer one to resume it",
        *context(ar).source, type, version, newest));
  if (version == 0) corrupt(ar, fmt::format("{} has class version 0, which no erl2d writes", type));
  if (version < (oldest_written ? oldest_written : newest)) context(ar).migrated = true;
}

void put_int(OutArchive& ar, int v) { ar(static_cast<std::int32_t>(v)); }
int get_int(InArchive& ar) { return get<std::int32_t>(ar); }

void put_bool(OutArchive& ar, bool v) { ar(static_cast<std::uint8_t>(v ? 1 : 0)); }
bool get_bool(InArchive& ar, const char* what) {
  const auto v = get<std::uint8_t>(ar);
  if (v > 1) corrupt(ar, fmt::format("{} is {}, not 0 or 1", what, v));
  return v == 1;
}

std::uint64_t get_count(InArchive& ar, const char* what, std::uint64_t max_count, std::uint64_t min_bytes) {
  const auto n = get<std::uint64_t>(ar);
  if (n > max_count) corrupt(ar, fmt::format("{} says {} elements, over the limit of {}", what, n, max_count));
  if (n > remaining(ar) / min_bytes)
    corrupt(ar, fmt::format("{} says {} elements of at least {} bytes each, but only {} payload bytes remain", what,
                            n, min_bytes, remaining(ar)));
  return n;
}

std::uint64_t get_length(InArchive& ar, const char* what) {
  const auto n = get<std::uint64_t>(ar);
  if (n > kMaxStringBytes)
    corrupt(ar, fmt::format("{} says {} bytes, over the limit of {}", what, n, kMaxStringBytes));
  if (n > remaining(ar))
    corrupt(ar, fmt::format("{} says {} bytes, but only {} payload bytes remain", what, n, remaining(ar)));
  return n;
}

void put_string(OutArchive& ar, const std::string& s) {
  ar(static_cast<std::uint64_t>(s.size()));
  ar(cereal::binary_data(s.data(), s.size()));
}
std::string get_string(InArchive& ar, const char* what) {
  std::string s(get_length(ar, what), '\0');
  ar(cereal::binary_data(s.data(), s.size()));
  return s;
}

void put_doubles(OutArchive& ar, const std::vector<double>& v) {
  ar(static_cast<std::uint64_t>(v.size()));
  ar(cereal::binary_data(v.data(), v.size() * sizeof(double)));
}
std::vector<double> get_doubles(InArchive& ar, const char* what) {
  std::vector<double> v(get_count(ar, what, kMaxVectorCount, sizeof(double)));
  ar(cereal::binary_data(v.data(), v.size() * sizeof(double)));
  return v;
}

DepthGuard::DepthGuard(InArchive& ar) : context_(context(ar)) {
  if (++context_.depth > kMaxTreeDepth)
    corrupt(ar, fmt::format("a body tree nests deeper than the limit of {} levels", kMaxTreeDepth));
}
DepthGuard::~DepthGuard() { --context_.depth; }

}  // namespace erl2d::io
