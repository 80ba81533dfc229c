#include "golden/build_stamp.h"

#include <fmt/format.h>

#include "core/build_info.h"
#include "io/snapshot_format.h"

namespace erl2d::golden {

void stamp_build(GoldenFile& g) {
  g.set_meta("build", io::build_fingerprint());
  g.set_meta("versions", fmt::format("erl2d {}, Box2D {}, Eigen {}, SLEEF {}", build::kVersion, build::kBox2d,
                                     build::kEigen, build::kSleef));
}

std::vector<std::string> meta_notes(const GoldenFile& golden, const GoldenFile& now, const std::string& golden_file) {
  std::vector<std::string> notes;
  const std::string gc = golden.meta_value("config_hash"), nc = now.meta_value("config_hash");
  if (gc != nc)
    notes.push_back(fmt::format("config differs: {} was made with config_hash {}, this one is {} (a divergence "
                                "below may come from the config)",
                                golden_file, gc.empty() ? "(none)" : gc, nc.empty() ? "(none)" : nc));
  const std::string gb = golden.meta_value("build"), nb = now.meta_value("build");
  if (gb != nb)
    notes.push_back(fmt::format("{} was made by another build ({}; this is {}): results are still promised "
                                "identical",
                                golden_file, gb.empty() ? "(none)" : gb, nb));
  return notes;
}

}  // namespace erl2d::golden
