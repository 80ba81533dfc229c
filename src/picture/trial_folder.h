#pragma once
// What a trial folder's pictures read (erl2d replay and render, the served page): the folder itself (a run folder with
// trial_KK/ inside is accepted with a trial index), its config, and one generation's rows of
// generations.csv (the best of them: runfolder/best_of_generation.h).
#include <string>
#include <vector>

#include "exp/config.h"
#include "runfolder/generation_row.h"

namespace erl2d::picture {

// DIR when it is a trial folder (runfolder::is_trial_folder), else DIR/trial_KK for `trial`;
// InputError when neither is.
std::string resolve_trial_folder(const std::string& dir, int trial);

// The trial's resolved config (TRIAL/config.toml).
exp::Config trial_config(const std::string& trial_dir);

// The rows of generation g, in population order; InputError naming the file when it has none.
std::vector<runfolder::GenerationRow> generation_rows(const std::string& trial_dir, int g);

}  // namespace erl2d::picture
