// io/value_codec.h: the same archive and the same per-type functions, one value at a time.
#include "io/value_codec.h"

#include <fmt/format.h>

#include <optional>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "io/archive.h"
#include "io/type_formats.h"

namespace erl2d::io {

struct ValueWriter::Impl {
  std::ostringstream out{std::ios::binary};
  std::optional<OutArchive> ar;
  Impl() { ar.emplace(out, OutArchive::Options::LittleEndian()); }
};

namespace {

OutArchive& open_archive(std::optional<OutArchive>& ar) {
  if (!ar) throw std::logic_error("io::ValueWriter: written to after bytes()");
  return *ar;
}

}  // namespace

ValueWriter::ValueWriter() : impl_(std::make_unique<Impl>()) {}
ValueWriter::~ValueWriter() = default;
void ValueWriter::u64(std::uint64_t v) { open_archive(impl_->ar)(v); }
void ValueWriter::i64(std::int64_t v) { open_archive(impl_->ar)(v); }
void ValueWriter::i32(int v) { put_int(open_archive(impl_->ar), v); }
void ValueWriter::boolean(bool v) { put_bool(open_archive(impl_->ar), v); }
void ValueWriter::f32(float v) { open_archive(impl_->ar)(v); }
void ValueWriter::f64(double v) { open_archive(impl_->ar)(v); }
void ValueWriter::text(const std::string& v) { put_string(open_archive(impl_->ar), v); }
void ValueWriter::morphology(const morph::Morphology& v) { open_archive(impl_->ar)(v); }
void ValueWriter::learner(const rl::LearnerState& v) { open_archive(impl_->ar)(v); }
void ValueWriter::learner_parts(const rl::LearnerState& v) { put_learner_parts(open_archive(impl_->ar), v.parts); }
void ValueWriter::individual(const evo::Individual& v) { open_archive(impl_->ar)(v); }
void ValueWriter::episode(const EpisodeDone& v) { open_archive(impl_->ar)(v); }
std::string ValueWriter::bytes() {
  open_archive(impl_->ar);
  impl_->ar.reset();  // flushes
  return std::move(impl_->out).str();
}

struct ValueReader::Impl {
  std::string source;
  ByteView bytes;
  std::istream in;
  LoadContext context;
  std::optional<ReadingArchive> ar;
  Impl(std::string_view b, std::string s) : source(std::move(s)), bytes(b), in(&bytes) {
    context.source = &source;
    context.bytes = &bytes;
    context.kind = "value";
  }
};

namespace {

// Runs f on this reader's archive, cereal's errors as corrupt data.
template <class F>
auto reading(ValueReader::Impl& impl, F f) {
  try {
    return f(*impl.ar);
  } catch (const cereal::Exception& e) {
    corrupt(*impl.ar, fmt::format("the value ends early ({})", e.what()));
  }
}

}  // namespace

ValueReader::ValueReader(std::string_view bytes, std::string source)
    : impl_(std::make_unique<Impl>(bytes, std::move(source))) {
  if (bytes.empty() || bytes[0] != 1)
    throw InputError(fmt::format("{}: corrupt value: it does not start with the little-endian portable-binary flag",
                                 impl_->source));
  impl_->ar.emplace(impl_->context, impl_->in);
}
ValueReader::~ValueReader() = default;

std::uint64_t ValueReader::u64() { return reading(*impl_, [](InArchive& ar) { return get<std::uint64_t>(ar); }); }
std::int64_t ValueReader::i64() { return reading(*impl_, [](InArchive& ar) { return get<std::int64_t>(ar); }); }
int ValueReader::i32() { return reading(*impl_, [](InArchive& ar) { return get_int(ar); }); }
bool ValueReader::boolean(const char* what) {
  return reading(*impl_, [what](InArchive& ar) { return get_bool(ar, what); });
}
float ValueReader::f32() { return reading(*impl_, [](InArchive& ar) { return get<float>(ar); }); }
double ValueReader::f64() { return reading(*impl_, [](InArchive& ar) { return get<double>(ar); }); }
std::string ValueReader::text(const char* what) {
  return reading(*impl_, [what](InArchive& ar) { return get_string(ar, what); });
}
morph::Morphology ValueReader::morphology() {
  return reading(*impl_, [](InArchive& ar) { return get<morph::Morphology>(ar); });
}
rl::LearnerState ValueReader::learner() {
  return reading(*impl_, [](InArchive& ar) { return get<rl::LearnerState>(ar); });
}
void ValueReader::learner_parts(rl::LearnerState& v) {
  reading(*impl_, [&](InArchive& ar) {
    get_learner_parts(ar, v);
    return 0;
  });
}
evo::Individual ValueReader::individual() {
  return reading(*impl_, [](InArchive& ar) { return get<evo::Individual>(ar); });
}
EpisodeDone ValueReader::episode() { return reading(*impl_, [](InArchive& ar) { return get<EpisodeDone>(ar); }); }
std::uint64_t ValueReader::count(const char* what, std::uint64_t min_bytes) {
  return reading(*impl_, [&](InArchive& ar) { return get_count(ar, what, kMaxVectorCount, min_bytes); });
}
bool ValueReader::migrated() const { return impl_->context.migrated; }

void ValueReader::finish() {
  if (impl_->bytes.remaining() != 0)
    throw InputError(fmt::format("{}: corrupt value: {} bytes left after the last value", impl_->source,
                                 impl_->bytes.remaining()));
}

}  // namespace erl2d::io
