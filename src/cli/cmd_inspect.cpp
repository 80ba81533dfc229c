// erl2d inspect SNAPSHOT: a snapshot as JSON for people (header, counters, every individual).
#include <fmt/format.h>

#include "cli/commands.h"
#include "io/snapshot_file.h"
#include "io/snapshot_json.h"

namespace erl2d::cli {
namespace {

int run_inspect(const std::string& path) {
  const io::LoadedSnapshot s = io::read_snapshot_file(path);
  fmt::print("{}", io::snapshot_to_json(s.snapshot, &s.info));
  return 0;
}

}  // namespace

Run setup_inspect(CLI::App& sub) {
  auto path = std::make_shared<std::string>();
  sub.add_option("snapshot", *path, "A snapshot file (trial_KK/snapshot.bin)")->required();
  return [path] { return run_inspect(*path); };
}

}  // namespace erl2d::cli
