#include "io/policy_file.h"

#include <fmt/format.h>

#include "core/error.h"
#include "core/file_io.h"
#include "io/snapshot_limits.h"
#include "io/value_codec.h"

namespace erl2d::io {
namespace {

constexpr const char* kMagic = "erl2d policy";
// 1: the learner without parts (every PPO policy, byte for byte as before parts existed);
// 2: the learner's parts follow it (an algorithm that has them: rl::LearnerState::parts).
constexpr int kVersion = 2;

}  // namespace

std::string encode_policy(const PolicyFile& p) {
  ValueWriter w;
  w.text(kMagic);
  const int version = p.learner.parts.empty() ? 1 : kVersion;
  w.i32(version);
  w.text(p.config_toml);
  w.text(p.source);
  w.u64(p.trial_seed);
  w.u64(p.individual);
  w.i32(p.controller);
  w.morphology(p.body);
  w.learner(p.learner);
  if (version >= 2) w.learner_parts(p.learner);
  w.u64(rl::hash_learner_state(p.learner));
  return w.bytes();
}

PolicyFile decode_policy(std::string_view bytes, const std::string& source) {
  ValueReader r(bytes, source);
  if (r.text("magic") != kMagic) throw InputError(fmt::format("{}: not an erl2d policy file", source));
  const int version = r.i32();
  if (version < 1 || version > kVersion)
    throw InputError(fmt::format("{}: policy file version {} (this erl2d reads versions 1 to {})", source, version, kVersion));
  PolicyFile p;
  p.config_toml = r.text("config");
  p.source = r.text("source");
  p.trial_seed = r.u64();
  p.individual = r.u64();
  p.controller = r.i32();
  if (p.controller < 0) throw InputError(fmt::format("{}: corrupt policy: controller {}", source, p.controller));
  p.body = r.morphology();
  p.learner = r.learner();
  if (version >= 2) {
    r.learner_parts(p.learner);
    if (p.learner.parts.empty())  // one policy, one file: without parts it is version 1
      throw InputError(fmt::format("{}: corrupt policy: version 2 with a learner that has no parts", source));
  }
  const std::uint64_t hash = r.u64();
  r.finish();
  if (hash != rl::hash_learner_state(p.learner))
    throw InputError(fmt::format("{}: corrupt policy: the learner does not match its hash", source));
  return p;
}

void write_policy_file(const std::string& path, const PolicyFile& p) { write_file_atomically(path, encode_policy(p)); }

PolicyFile read_policy_file(const std::string& path) {
  return decode_policy(read_file(path, kMaxSnapshotFileBytes, "policy file"), path);
}

}  // namespace erl2d::io
