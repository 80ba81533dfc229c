#include "mpi/message.h"

#include <fmt/format.h>

#include "core/error.h"
#include "io/value_codec.h"

namespace erl2d::mpi {
namespace {
constexpr std::uint64_t kMessageVersion = 1;  // layout of a message; bump on any change
}

std::string encode_message(const Message& m) {
  io::ValueWriter w;
  w.u64(kMessageVersion);
  w.u64(static_cast<std::uint64_t>(m.kind));
  w.u64(m.call);
  w.u64(m.index);
  w.i64(m.value);
  w.boolean(m.flag);
  w.text(m.payload);
  return w.bytes();
}

Message decode_message(std::string_view bytes, const std::string& source) {
  io::ValueReader r(bytes, source);
  if (const auto v = r.u64(); v != kMessageVersion)
    throw InputError(fmt::format("{}: corrupt message: layout version {}, this build speaks version {} (every rank "
                                 "must run the same erl2d)",
                                 source, v, kMessageVersion));
  Message m;
  const auto kind = r.u64();
  if (kind < static_cast<std::uint64_t>(Kind::hello) || kind > static_cast<std::uint64_t>(Kind::stop))
    throw InputError(fmt::format("{}: corrupt message: unknown kind {}", source, kind));
  m.kind = static_cast<Kind>(kind);
  m.call = r.u64();
  m.index = r.u64();
  m.value = r.i64();
  m.flag = r.boolean("a message's flag");
  m.payload = r.text("a message's payload");
  r.finish();
  return m;
}

}  // namespace erl2d::mpi
