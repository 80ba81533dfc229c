#pragma once
// A trained controller in a file of its own (erl2d export-policy, erl2d.Policy.save): the learner
// state with the body it drives and the config that made both, so that a program can act with it,
// inspect it or load it back bit for bit, with no run folder.
//
// Layout: the value codec's encoding (value_codec.h: every length checked, every class versioned)
// of, in order: the text "erl2d policy", the format version (1, or 2 when the learner has parts),
// the config (TOML text), where it came from (text, for people), the trial seed, the individual,
// the controller, the body (morphology) and the learner state (version 2: then its parts,
// io/type_formats.h), then the learner's hash (hash_learner_state) as a check.
#include <cstdint>
#include <string>
#include <string_view>

#include "morph/morphology.h"
#include "rl/learner_state.h"

namespace erl2d::io {

struct PolicyFile {
  std::string config_toml;      // the trial's resolved config ([sim], [env] and the learner's keys)
  std::string source;           // "runs/course/trial_00, generation 19, individual 212" (for people)
  std::uint64_t trial_seed = 0;
  std::uint64_t individual = 0;
  int controller = 0;
  morph::Morphology body;
  rl::LearnerState learner;
};

std::string encode_policy(const PolicyFile& p);
// InputError "SOURCE: ..." for bytes that are not a policy file of a version this build reads, or
// whose learner does not match its hash.
PolicyFile decode_policy(std::string_view bytes, const std::string& source);

// Crash-safe write (core/file_io.h) and size-capped read of a policy file.
void write_policy_file(const std::string& path, const PolicyFile& p);
PolicyFile read_policy_file(const std::string& path);

}  // namespace erl2d::io
