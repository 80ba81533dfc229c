#pragma once
// What each fuzz target does with one input, shared with the regression test that replays the
// inputs the fuzzers found (tests/fuzz/test_fuzz_regressions.cpp), so both run the same code.
//
// A reader may refuse an input only with erl2d::InputError or erl2d::RuntimeError (the errors
// the CLI maps to exit codes 2 and 1). These functions let every other exception escape, and
// check round trips with check(), so that libFuzzer and the regression test report them.
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

namespace erl2d::fuzz {

// Each returns true when the reader accepted the input, false when it refused it with an
// InputError or RuntimeError.

// The morphology reader: parse_morphology; a good tree must write and read back to itself.
bool morphology(std::string_view bytes);
// The config reader: parse_config; to_toml of a good config must read back to the same config.
bool config(std::string_view bytes);
// The seed-list reader: parse_seed_list.
bool seed_list(std::string_view bytes);
// The snapshot decoder. Input that starts with the magic is decoded as a whole file
// (decode_snapshot); anything else as a payload (decode_payload), so that mutations reach the
// payload reader instead of stopping at a checksum. A good snapshot is also dumped as JSON (what
// `erl2d inspect` prints) and must encode back to the same payload.
bool snapshot(std::string_view bytes);

// A broken invariant on input the reader accepted: print it and abort (a finding).
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "erl2d fuzz: invariant broken: %s\n", what);
  std::abort();
}
inline void check(bool ok, const char* what) {
  if (!ok) broken(what);
}

}  // namespace erl2d::fuzz
