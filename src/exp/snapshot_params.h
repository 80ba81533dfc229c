#pragma once
// When a trial writes snapshots ([snapshots] in a config). These settings never change results,
// so they are left out of the config hash: a run may be resumed with other settings.
#include <string>

namespace erl2d::exp {

struct SnapshotParams {
  int every_episodes = 0;       // also snapshot inside a generation after every this many finished episodes
                                // of the trial (0 = only after generations; typical 20-100)
  std::string keep = "last";    // "last": snapshot.bin and snapshot.prev.bin; "all": also the state at the
                                // start of every generation as snapshots/gen_GGG.bin (erl2d replay reads them)
};

// Throws InputError naming the config key of the first value out of range.
void validate(const SnapshotParams& p);

}  // namespace erl2d::exp
