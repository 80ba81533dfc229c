#include "fuzz/fuzz_inputs.h"

#include <vector>

#include "core/error.h"
#include "exp/config.h"
#include "exp/seed_list.h"
#include "io/snapshot_format.h"
#include "io/snapshot_json.h"
#include "io/snapshot_payload.h"
#include "morph/mjcf_reader.h"
#include "morph/mjcf_writer.h"
#include "morph/without_locations.h"

namespace erl2d::fuzz {
namespace {

// Runs f; true when it returns, false when it refuses with an erl2d error. Every other
// exception escapes to the caller (libFuzzer reports it as a crash).
template <class F>
bool accepted(F&& f) {
  try {
    f();
    return true;
  } catch (const InputError&) {
    return false;
  } catch (const RuntimeError&) {
    return false;
  }
}

}  // namespace

bool morphology(std::string_view bytes) {
  return accepted([&] {
    std::vector<std::string> warnings;
    const morph::Morphology m = morph::parse_morphology(bytes, "fuzz.xml", {}, &warnings);
    // The canonical text of an accepted tree must read back to the same tree (run folders and
    // snapshots rely on it).
    const std::string text = morph::write_morphology(m);
    morph::Morphology again;
    try {
      again = morph::parse_morphology(text, "fuzz.xml");
    } catch (const InputError&) {
      broken("an accepted morphology's canonical text is refused");
    }
    check(morph::without_locations(again) == morph::without_locations(m), "write then read changes a morphology");
    check(morph::write_morphology(again) == text, "the canonical text is not stable");
  });
}

bool config(std::string_view bytes) {
  return accepted([&] {
    const exp::Config c = exp::parse_config(bytes, "fuzz.toml");
    // resume parses the resolved text a snapshot holds and requires the same hash.
    const std::string text = exp::to_toml(c);
    exp::Config again;
    try {
      again = exp::parse_config(text, "fuzz.toml");
    } catch (const InputError&) {
      broken("an accepted config's resolved TOML is refused");
    }
    check(exp::to_toml(again) == text, "to_toml then parse_config changes a config");
  });
}

bool seed_list(std::string_view bytes) {
  return accepted([&] { exp::parse_seed_list(bytes, "fuzz.txt"); });
}

bool snapshot(std::string_view bytes) {
  return accepted([&] {
    io::TrialSnapshot s;
    io::SnapshotInfo info;
    std::string_view payload = bytes;
    const bool whole_file = bytes.substr(0, io::kSnapshotMagic.size()) == io::kSnapshotMagic;
    if (whole_file) {
      s = io::decode_snapshot(bytes, "fuzz.bin", &info);
      payload = bytes.substr(info.header_bytes);
    } else {
      s = io::decode_payload(bytes, "fuzz.bin");
    }
    io::snapshot_to_json(s, whole_file ? &info : nullptr);  // what `erl2d inspect` prints
    // One state, one file: a decoded snapshot encodes back to the bytes it came from.
    check(io::encode_payload(s) == payload, "decode then encode changes a snapshot payload");
  });
}

}  // namespace erl2d::fuzz
