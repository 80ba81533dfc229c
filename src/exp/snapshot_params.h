#pragma once
// When a trial writes snapshots ([snapshots] in a config). These settings never change results,
// so they are left out of the config hash: a run may be resumed with other settings.
#include <concepts>
#include <string>
#include <type_traits>

#include "core/config_field.h"

namespace erl2d::exp {

enum class SnapshotKeep {
  kLast,  // "last": snapshot.bin and snapshot.prev.bin only
  kAll,   // "all": also the state at the start of every generation, snapshots/gen_GGG.bin
};

}  // namespace erl2d::exp

template <>
struct erl2d::ConfigNames<erl2d::exp::SnapshotKeep> {
  static constexpr std::array<std::pair<exp::SnapshotKeep, const char*>, 2> values{
      {{exp::SnapshotKeep::kLast, "last"}, {exp::SnapshotKeep::kAll, "all"}}};
};

namespace erl2d::exp {

struct SnapshotParams {
  int every_episodes = 0;       // also snapshot inside a generation after every this many finished episodes
                                // of the trial (0 = only after generations; typical 20-100)
  SnapshotKeep keep = SnapshotKeep::kLast;  // snapshots.keep: "last", or "all" (erl2d replay reads the
                                            // snapshots/gen_GGG.bin it keeps)
};

// The keys of [snapshots], in file order (core/config_field.h).
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, SnapshotParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"every_episodes", "episodes"}, p.every_episodes);
  v(FieldInfo{"keep"}, p.keep);
}

// Throws InputError naming the config key of the first value out of range.
void validate(const SnapshotParams& p);

}  // namespace erl2d::exp
