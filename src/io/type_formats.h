#pragma once
// How each type io writes is laid out in the archive (private to io; io/archive.h): cereal finds
// these save/load functions by argument-dependent lookup on its archive types, so they live in
// namespace cereal. Every class is versioned from its first format on (CEREAL_CLASS_VERSION
// below); fields are written in declaration order, never reordered within a class version. A
// load checks what it reads as io/archive.h's readers do and refuses a bad value as corrupt.
// TrialSnapshot's own layout and its versions are snapshot_payload.cpp's.
#include <cstdint>

#include <cereal/cereal.hpp>

#include "evo/individual.h"
#include "io/archive.h"
#include "io/class_versions.h"
#include "io/trial_snapshot.h"
#include "morph/morphology.h"
#include "rl/learner_state.h"
#include "runfolder/controller_row.h"
#include "runfolder/episode_row.h"
#include "runfolder/failure_row.h"
#include "runfolder/generation_row.h"

// Every serialised type is versioned from the first format on, so a later erl2d can read old
// snapshots (by branching on the version) and an old erl2d refuses new ones clearly.
CEREAL_CLASS_VERSION(erl2d::morph::Vec2, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Geom, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Joint, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Motor, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Body, 1)
CEREAL_CLASS_VERSION(erl2d::morph::RootJoints, 1)
CEREAL_CLASS_VERSION(erl2d::morph::Morphology, 1)
CEREAL_CLASS_VERSION(erl2d::evo::Individual, 1)
CEREAL_CLASS_VERSION(erl2d::StreamState, 1)
CEREAL_CLASS_VERSION(erl2d::rl::RunningStats, 1)
CEREAL_CLASS_VERSION(erl2d::nn::Linear<float>, 1)
CEREAL_CLASS_VERSION(erl2d::nn::MlpParams<float>, 1)
CEREAL_CLASS_VERSION(erl2d::nn::PolicyParams, 1)
CEREAL_CLASS_VERSION(erl2d::nn::AdamState<erl2d::nn::PolicyParams>, 1)
CEREAL_CLASS_VERSION(erl2d::rl::LearnerState, erl2d::io::kLearnerStateClassVersion)
CEREAL_CLASS_VERSION(erl2d::io::EpisodeDone, 2)  // 2 added the gait measures
CEREAL_CLASS_VERSION(erl2d::runfolder::GenerationRow, erl2d::runfolder::kGenerationRowVersion)
CEREAL_CLASS_VERSION(erl2d::runfolder::EpisodeRow, erl2d::runfolder::kEpisodeRowVersion)
CEREAL_CLASS_VERSION(erl2d::runfolder::FailureRow, erl2d::runfolder::kFailureRowVersion)
CEREAL_CLASS_VERSION(erl2d::runfolder::ControllerRow, erl2d::runfolder::kControllerRowVersion)

namespace cereal {

using erl2d::io::InArchive;
using erl2d::io::OutArchive;
namespace rf = erl2d::runfolder;

namespace em = erl2d::morph;
namespace io = erl2d::io;

void save(OutArchive& ar, const em::Vec2& v, std::uint32_t version);
void load(InArchive& ar, em::Vec2& v, std::uint32_t version);
void save(OutArchive& ar, const em::Geom& g, std::uint32_t version);
void load(InArchive& ar, em::Geom& g, std::uint32_t version);
void save(OutArchive& ar, const em::Joint& j, std::uint32_t version);
void load(InArchive& ar, em::Joint& j, std::uint32_t version);
void save(OutArchive& ar, const em::Motor& m, std::uint32_t version);
void load(InArchive& ar, em::Motor& m, std::uint32_t version);
void save(OutArchive& ar, const em::Body& b, std::uint32_t version);
void load(InArchive& ar, em::Body& b, std::uint32_t version);
void save(OutArchive& ar, const em::RootJoints& r, std::uint32_t version);
void load(InArchive& ar, em::RootJoints& r, std::uint32_t version);
void save(OutArchive& ar, const em::Morphology& m, std::uint32_t version);
void load(InArchive& ar, em::Morphology& m, std::uint32_t version);
void save(OutArchive& ar, const erl2d::evo::Individual& i, std::uint32_t version);
void load(InArchive& ar, erl2d::evo::Individual& i, std::uint32_t version);
void save(OutArchive& ar, const erl2d::StreamState& s, std::uint32_t version);
void load(InArchive& ar, erl2d::StreamState& s, std::uint32_t version);
void save(OutArchive& ar, const erl2d::rl::RunningStats& s, std::uint32_t version);
void load(InArchive& ar, erl2d::rl::RunningStats& s, std::uint32_t version);
void save(OutArchive& ar, const erl2d::nn::Linear<float>& l, std::uint32_t version);
void load(InArchive& ar, erl2d::nn::Linear<float>& l, std::uint32_t version);
void save(OutArchive& ar, const erl2d::nn::MlpParams<float>& p, std::uint32_t version);
void load(InArchive& ar, erl2d::nn::MlpParams<float>& p, std::uint32_t version);
void save(OutArchive& ar, const erl2d::nn::PolicyParams& p, std::uint32_t version);
void load(InArchive& ar, erl2d::nn::PolicyParams& p, std::uint32_t version);
void save(OutArchive& ar, const erl2d::nn::AdamState<erl2d::nn::PolicyParams>& a, std::uint32_t version);
void load(InArchive& ar, erl2d::nn::AdamState<erl2d::nn::PolicyParams>& a, std::uint32_t version);
void save(OutArchive& ar, const erl2d::rl::LearnerState& s, std::uint32_t version);
void load(InArchive& ar, erl2d::rl::LearnerState& s, std::uint32_t version);
void save(OutArchive& ar, const io::EpisodeDone& e, std::uint32_t version);
void load(InArchive& ar, io::EpisodeDone& e, std::uint32_t version);
void save(OutArchive& ar, const rf::GenerationRow& r, std::uint32_t version);
void load(InArchive& ar, rf::GenerationRow& r, std::uint32_t version);
void save(OutArchive& ar, const rf::EpisodeRow& r, std::uint32_t version);
void load(InArchive& ar, rf::EpisodeRow& r, std::uint32_t version);
void save(OutArchive& ar, const rf::FailureRow& r, std::uint32_t version);
void load(InArchive& ar, rf::FailureRow& r, std::uint32_t version);
void save(OutArchive& ar, const rf::ControllerRow& r, std::uint32_t version);
void load(InArchive& ar, rf::ControllerRow& r, std::uint32_t version);

}  // namespace cereal

namespace erl2d::io {

// A learner's parts (rl::LearnerState::parts), which its cereal layout (version 2, above) leaves
// out so that a PPO learner's bytes stay what they were: a count, then per part its name and its
// values. Written after the learner by the formats that hold one: the snapshot from version 5,
// the evaluation task codec, policy files from version 2. The reader checks the limits of
// io/snapshot_limits.h (kMaxLearnerParts, names of kMaxPartNameBytes of [a-z0-9_]).
void put_learner_parts(OutArchive& ar, const std::vector<rl::LearnerPart>& parts);
void get_learner_parts(InArchive& ar, rl::LearnerState& s);

}  // namespace erl2d::io
