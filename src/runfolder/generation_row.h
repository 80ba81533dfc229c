#pragma once
// One row of generations.csv: one individual in one generation, after its evaluation.
// docs/experiments.md describes the columns for readers; this list is what writes and reads them.
#include <concepts>
#include <cstdint>
#include <string>
#include <type_traits>

#include "runfolder/column.h"
#include "runfolder/gait_cells.h"

namespace erl2d::runfolder {

struct GenerationRow {
  int generation = 0;                // generation index from 0 (RL-only: a block of episodes)
  std::uint64_t individual = 0;      // individual id, unique within the trial
  std::int64_t parent = -1;          // the parent's id, -1 for the initial population
  int age = 0;                       // AFPO age, generations survived
  int segments = 0;                  // body segments
  int motors = 0;                    // motorised hinges
  float fitness = 0;                 // torso x after the last episode, m; NaN for a failed evaluation
  double last_return = 0;            // the last episode's sum of unscaled rewards; NaN for a failed one
  std::string morphology_file;       // the body's file, relative to the trial folder (morphology_file())
  std::uint64_t morphology_hash = 0; // morph::morphology_hash of the body
  std::uint64_t learner_hash = 0;    // hash of the controller after the last episode
  // The last episode's gait measures (version 2; gait_cells.h).
  Gait gait = {};
};

// The row's class version in snapshots: the highest `since` of its columns.
inline constexpr int kGenerationRowVersion = 2;

// The columns, in file order (csv_table.h). A new column is one line here (with `since` the
// next version, and kGenerationRowVersion raised to it) plus its line in docs/experiments.md.
template <class Row, class Visit>
  requires std::same_as<std::remove_const_t<Row>, GenerationRow>  // GenerationRow or const GenerationRow
void visit_columns(Row& r, Visit&& v) {
  v(Column{.name = "generation", .min = 0}, r.generation);
  v(Column{.name = "individual"}, r.individual);
  v(Column{.name = "parent", .min = -1}, r.parent);
  v(Column{.name = "age", .min = 0}, r.age);
  v(Column{.name = "segments", .min = 0}, r.segments);
  v(Column{.name = "motors", .min = 0}, r.motors);
  v(Column{.name = "fitness"}, r.fitness);
  v(Column{.name = "last_return"}, r.last_return);
  v(Column{.name = "morphology_file", .format = CellFormat::kText}, r.morphology_file);
  v(Column{.name = "morphology_hash", .format = CellFormat::kHex64}, r.morphology_hash);
  v(Column{.name = "learner_hash", .format = CellFormat::kHex64}, r.learner_hash);
  visit_gait_columns(r.gait, 2, v);
}

}  // namespace erl2d::runfolder
