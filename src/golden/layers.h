#pragma once
// The layer goldens (golden/NAME.csv): deterministic math, RNG streams, physics, one PPO update,
// a short training. Each is recomputed from scratch in a fraction of a second and compared
// exactly with its file.
#include <optional>
#include <string>
#include <vector>

#include "golden/divergence.h"
#include "golden/table.h"

namespace erl2d::golden {

struct Layer {
  const char* name;                             // file stem in golden/ and the golden's name
  const char* what;                             // one line for listings
  GoldenFile (*make)(const std::string& root);  // computes it now; ROOT is the source tree
};

// In order, lowest layer first.
const std::vector<Layer>& layers();
// The layer named `name`; InputError listing the names when there is none.
const Layer& find_layer(const std::string& name);

// DIR/NAME.csv
std::string layer_file(const std::string& golden_dir, const Layer& layer);

struct LayerCheck {
  std::string file;                       // the golden compared
  std::vector<std::string> notes;         // config or build differences (build_stamp.h)
  std::optional<Divergence> divergence;   // the first one; none = identical
};

// Recomputes the layer and compares it with its golden in `golden_dir` (InputError when the
// file is missing or malformed).
LayerCheck check_layer(const Layer& layer, const std::string& root, const std::string& golden_dir);

}  // namespace erl2d::golden
