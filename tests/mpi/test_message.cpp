// The messages ranks exchange read back bit for bit, and bad bytes are refused with a message
// that names where they came from.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "mpi/message.h"

using erl2d::mpi::Kind;
using erl2d::mpi::Message;

TEST_CASE("an MPI message reads back field for field", "[mpi][message]") {
  const Message m{.kind = Kind::episode, .call = 7, .index = 3, .value = -2, .flag = true,
                  .payload = std::string("\0bytes\xff", 7)};
  const Message back = erl2d::mpi::decode_message(erl2d::mpi::encode_message(m), "rank 1");
  CHECK(back.kind == m.kind);
  CHECK(back.call == m.call);
  CHECK(back.index == m.index);
  CHECK(back.value == m.value);
  CHECK(back.flag == m.flag);
  CHECK(back.payload == m.payload);
}

TEST_CASE("a corrupt MPI message is an InputError naming its source", "[mpi][message]") {
  const std::string bytes = erl2d::mpi::encode_message({.kind = Kind::stop, .payload = {}});
  CHECK_THROWS_WITH(erl2d::mpi::decode_message(bytes.substr(0, bytes.size() - 3), "a message from rank 2"),
                    Catch::Matchers::StartsWith("a message from rank 2: corrupt"));
  std::string unknown = bytes;
  unknown[9] = 42;  // the kind, just after the endianness flag and the version
  CHECK_THROWS_AS(erl2d::mpi::decode_message(unknown, "rank 2"), erl2d::InputError);
  CHECK_THROWS_AS(erl2d::mpi::decode_message(bytes + "x", "rank 2"), erl2d::InputError);
}
