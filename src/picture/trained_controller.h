#pragma once
// A trained controller taken out of a run: generation G's individual (default its best) with its
// controller as it stands at the end of G's evaluation, the state `erl2d replay` shows, recomputed
// from the snapshot of the start of G through the trial's own evaluation and checked: its learner
// hash must equal the record's (generations.csv, or controllers.csv for a controller of several)
// bit for bit. erl2d export-policy and erl2d.Policy.load take it from here.
#include "io/policy_file.h"
#include "picture/checked_replay.h"

namespace erl2d::picture {

// InputError as checked_replay (no snapshot of the start of G, no such individual); RuntimeError
// when the recomputed controller differs from the record (another build or machine) or its
// evaluation failed.
io::PolicyFile trained_controller(const ReplayRequest& request);

}  // namespace erl2d::picture
