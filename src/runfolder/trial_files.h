#pragma once
// The names inside a run folder (docs/experiments.md):
//
//   RUN/trial_KK/                   one folder per trial, KK its index (two digits or more)
//   trial_KK/config.toml            the resolved config
//   trial_KK/manifest.json          build, seed, config hash, progress (manifest.h)
//   trial_KK/generations.csv        GenerationRow per individual per generation
//   trial_KK/episodes.csv           EpisodeRow per episode
//   trial_KK/failures.csv           FailureRow per failed evaluation
//   trial_KK/controllers.csv        ControllerRow per episode of every controller (controllers_per_body > 1 only)
//   trial_KK/morphologies/ind_NNNN.xml  every individual's body, written when it is created
//   trial_KK/best/gen_GGG.xml       the best body of each generation
//   trial_KK/snapshots/gen_GGG.bin  with [snapshots] keep = "all": the state before generation GGG
//   trial_KK/liveness.json          while a process runs the trial: its host, pid and heartbeat (liveness.h)
//   trial_KK/selection_override.txt only when the config's selection was a stand-in (Python's
//                                   erl2d.run(..., selection_override=...)): what it was, in words
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace erl2d::runfolder {

inline constexpr const char* kConfigFile = "config.toml";
inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kGenerationsFile = "generations.csv";
inline constexpr const char* kEpisodesFile = "episodes.csv";
inline constexpr const char* kFailuresFile = "failures.csv";
// Only when experiment.controllers_per_body > 1: every controller's episodes, and which won.
inline constexpr const char* kControllersFile = "controllers.csv";
inline constexpr const char* kMorphologiesFolder = "morphologies";
inline constexpr const char* kBestFolder = "best";
inline constexpr const char* kSnapshotHistoryFolder = "snapshots";
// Wall-clock seconds per generation: the one file of a trial folder that is not reproducible
// (it differs between any two runs), so goldens and byte-identity checks leave it out.
inline constexpr const char* kTimingFile = "timing.csv";
// Written when the trial's selection was overridden (evo::SelectionOverride): a resume without the
// same stand-in would go on with the registered operator and silently give other results, so
// resume refuses it.
inline constexpr const char* kSelectionOverrideFile = "selection_override.txt";

// "trial_07": the folder of trial k in a run folder.
std::string trial_folder_name(int k);

// The trial index a folder name stands for ("trial_07" -> 7, "trial_123" -> 123), nullopt for
// any other name (trial_7, trial_007: exactly what trial_folder_name writes).
std::optional<int> trial_index_of(std::string_view folder_name);

// The trial index of the folder at `dir` by its name ("runs/x/trial_03" or "runs/x/trial_03/"
// -> 3), nullopt when its name is not one trial_folder_name writes.
std::optional<int> trial_index_of_folder(const std::string& dir);

// "morphologies/ind_0012.xml": individual `id`'s body, relative to the trial folder.
std::string morphology_file(std::uint64_t id);

// "best/gen_004.xml": the best body of generation g.
std::string best_body_file(int g);

// "snapshots/gen_004.bin": the state at the start of generation g ([snapshots] keep = "all").
std::string history_snapshot_file(int g);

// True when `dir` is a trial folder: it holds manifest.json, which a trial writes with
// config.toml and generations.csv before its first generation (a run folder holds trial_KK
// folders instead). The one test every reader of run folders uses.
bool is_trial_folder(const std::string& dir);

// The trial folders directly inside `run_dir` (names trial_KK), in index order; empty when
// there are none or run_dir is not a folder; InputError when the folder cannot be listed.
std::vector<std::string> trial_folders_in(const std::string& run_dir);

}  // namespace erl2d::runfolder
