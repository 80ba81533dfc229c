#pragma once
// Which trial folders a report reads, from the folders named on the command line.
#include <string>
#include <vector>

namespace erl2d::report {

// Each of `dirs` is a trial folder (it holds manifest.json) or a run folder (its trial_KK
// subfolders, in trial order, are the trials). Returns the trial folders in that order;
// InputError naming the folder when it is neither or does not exist.
std::vector<std::string> find_trial_folders(const std::vector<std::string>& dirs);

}  // namespace erl2d::report
