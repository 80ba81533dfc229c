#include "exp/snapshot_params.h"

#include "core/error.h"

namespace erl2d::exp {

void validate(const SnapshotParams& p) {
  require_config(p.every_episodes >= 0 && p.every_episodes <= 100000000, "snapshots.every_episodes",
                 "must be in [0, 100000000]; 0 snapshots after every generation only");
}

}  // namespace erl2d::exp
