#include "io/snapshot_payload.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "io/archive.h"
#include "io/type_formats.h"

namespace erl2d::io {
namespace {

namespace io = erl2d::io;
namespace rf = erl2d::runfolder;

// TrialSnapshot, called with its version (written before it, as cereal writes a class version).
void save_trial_snapshot(OutArchive& ar, const TrialSnapshot& s, std::uint32_t version) {
  io::put_string(ar, s.config_toml);
  ar(s.config_hash);
  io::put_int(ar, s.trial);
  ar(s.seed);
  io::put_int(ar, s.next_generation);
  ar(s.next_id);
  io::put_vector(ar, s.population);
  // Controller 0's learners where every version has them; the others after, from version 4.
  const auto first = [](const io::ControllerLearner& c) { return c.controller == 0; };
  const auto firsts = static_cast<std::uint64_t>(std::count_if(s.learners.begin(), s.learners.end(), first));
  ar(firsts);
  for (const io::ControllerLearner& c : s.learners)
    if (first(c)) ar(c.individual, c.learner);
  // Version 3: the results as rows (versions 1 and 2 held the CSV files' text).
  io::put_vector(ar, s.generation_rows);
  io::put_vector(ar, s.episode_rows);
  io::put_vector(ar, s.failure_rows);
  ar(static_cast<std::uint64_t>(s.generation_episodes.size()));
  for (const auto& done : s.generation_episodes) io::put_vector(ar, done);
  if (version < 4) return;
  // Version 4: several controllers per body.
  io::put_int(ar, s.controllers);
  ar(static_cast<std::uint64_t>(s.learners.size()) - firsts);
  for (const io::ControllerLearner& c : s.learners) {
    if (first(c)) continue;
    ar(c.individual);
    io::put_int(ar, c.controller);
    ar(c.learner);
  }
  io::put_vector(ar, s.controller_rows);
  if (version < 5) return;
  // Version 5: every learner's parts (rl::LearnerState::parts), in the learner order of the state.
  for (const io::ControllerLearner& c : s.learners) io::put_learner_parts(ar, c.learner.parts);
}
void load_trial_snapshot(InArchive& ar, TrialSnapshot& s, std::uint32_t version) {
  // Version 3 is still written (one controller per body), 4 for several: older ones migrate.
  io::check_version(ar, version, "TrialSnapshot", io::kTrialSnapshotClassVersion, 3);
  s.config_toml = io::get_string(ar, "the config text");
  ar(s.config_hash);
  s.trial = io::get_int(ar);
  ar(s.seed);
  s.next_generation = io::get_int(ar);
  ar(s.next_id);
  io::get_vector(ar, s.population, "the population", io::kMaxVectorCount, io::kMinIndividualBytes);
  const std::uint64_t n = io::get_count(ar, "the learner list", io::kMaxVectorCount, io::kMinLearnerBytes);
  s.learners.clear();  // controller 0's here; a version 4 snapshot's others are merged in below
  s.learners.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 64)));
  for (std::uint64_t i = 0; i < n; ++i) {
    io::ControllerLearner& c = s.learners.emplace_back();
    ar(c.individual, c.learner);
    if (i > 0 && c.individual <= s.learners[i - 1].individual)
      io::corrupt(ar, fmt::format("learner ids are not ascending ({} after {})", c.individual,
                                  s.learners[i - 1].individual));
  }
  s.generation_rows.clear();
  s.episode_rows.clear();
  s.failure_rows.clear();
  s.generation_episodes.clear();
  if (version >= 3) {
    io::get_vector(ar, s.generation_rows, "the generations rows", io::kMaxVectorCount, io::kMinGenerationRowBytes);
    io::get_vector(ar, s.episode_rows, "the episodes rows", io::kMaxVectorCount, io::kMinEpisodeRowBytes);
    io::get_vector(ar, s.failure_rows, "the failures rows", io::kMaxVectorCount, io::kMinFailureRowBytes);
  } else {
    s.generation_rows = io::rows_of_text<rf::GenerationRow>(ar, io::get_string(ar, "the generations CSV"), "generations.csv");
    if (version < 2) return;  // written between generations, before episodes.csv existed
    s.episode_rows = io::rows_of_text<rf::EpisodeRow>(ar, io::get_string(ar, "the episodes CSV"), "episodes.csv");
    s.failure_rows = io::rows_of_text<rf::FailureRow>(ar, io::get_string(ar, "the failures CSV"), "failures.csv");
  }
  const std::uint64_t listed =
      io::get_count(ar, "the generation in progress", io::kMaxVectorCount, io::kMinEpisodeListBytes);
  s.generation_episodes.resize(static_cast<std::size_t>(listed));
  for (auto& done : s.generation_episodes)
    io::get_vector(ar, done, "an individual's finished episodes", io::kMaxVectorCount, io::kMinEpisodeBytes);
  s.controllers = 1;
  s.controller_rows.clear();
  if (version >= 4) {
    s.controllers = io::get_int(ar);
    const int fewest = version >= 5 ? 1 : 2;  // version 4 was written for several only; 5 for any count
    if (s.controllers < fewest || s.controllers > 16)
      io::corrupt(ar, fmt::format("{} controllers per body, not in [{}, 16] (version {})", s.controllers, fewest,
                                  version));
    const std::uint64_t n =
        io::get_count(ar, "the controller learner list", io::kMaxVectorCount, io::kMinControllerLearnerBytes);
    std::vector<io::ControllerLearner> others;  // controllers 1..K-1
    others.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(n, 64)));
    for (std::uint64_t i = 0; i < n; ++i) {
      io::ControllerLearner& c = others.emplace_back();
      ar(c.individual);
      c.controller = io::get_int(ar);
      ar(c.learner);
      if (c.controller < 1 || c.controller >= s.controllers)
        io::corrupt(ar, fmt::format("individual {}'s controller {} is not in [1, {}]", c.individual, c.controller,
                                s.controllers - 1));
      if (i > 0) {
        const io::ControllerLearner& p = others[i - 1];
        if (c.individual < p.individual || (c.individual == p.individual && c.controller <= p.controller))
          io::corrupt(ar, fmt::format("controller learners are not ascending (individual {} controller {} after "
                                  "individual {} controller {})",
                                  c.individual, c.controller, p.individual, p.controller));
      }
    }
    std::vector<io::ControllerLearner> all;
    all.reserve(s.learners.size() + others.size());
    std::merge(std::make_move_iterator(s.learners.begin()), std::make_move_iterator(s.learners.end()),
               std::make_move_iterator(others.begin()), std::make_move_iterator(others.end()),
               std::back_inserter(all), io::by_individual_and_controller);
    s.learners = std::move(all);
    io::get_vector(ar, s.controller_rows, "the controllers rows", io::kMaxVectorCount, io::kMinControllerRowBytes);
    if (s.controllers == 1 && !s.controller_rows.empty())  // (other controllers were refused above)
      io::corrupt(ar, "a snapshot with one controller per body holds controllers.csv rows");
  }
  if (version >= 5) {
    bool any = false;
    for (io::ControllerLearner& c : s.learners) {
      io::get_learner_parts(ar, c.learner);
      any = any || !c.learner.parts.empty();
    }
    // One state, one file: without parts this state is written as version 3 or 4.
    if (!any) io::corrupt(ar, "a version 5 snapshot whose learners have no parts (it would be version 3 or 4)");
  }
  const std::uint64_t evaluations = s.population.size() * static_cast<std::uint64_t>(s.controllers);
  if (listed != 0 && listed != evaluations)
    io::corrupt(ar, fmt::format("the generation in progress lists {} evaluations, but the population has {} x {} "
                            "controllers",
                            listed, s.population.size(), s.controllers));
}

}  // namespace

std::string encode_payload(const TrialSnapshot& s) {
  for (std::size_t i = 1; i < s.learners.size(); ++i)
    if (!by_individual_and_controller(s.learners[i - 1], s.learners[i]))
      throw std::invalid_argument("io: snapshot learners must be in strictly ascending (individual, controller) order");
  if (s.controllers < 1)
    throw std::invalid_argument("io: a snapshot has at least one controller per body");
  for (const ControllerLearner& c : s.learners)
    if (c.controller < 0 || c.controller >= s.controllers)
      throw std::invalid_argument("io: a snapshot learner's controller is outside 0 .. controllers - 1");
  if (s.controllers == 1 && !s.controller_rows.empty())
    throw std::invalid_argument("io: a snapshot with one controller per body holds no controllers.csv rows");
  // One controller per body: version 3, the bytes every earlier build wrote; several: version 4;
  // learners with parts of their own (an algorithm other than PPO): version 5.
  const bool parts = std::any_of(s.learners.begin(), s.learners.end(),
                                 [](const ControllerLearner& c) { return !c.learner.parts.empty(); });
  const std::uint32_t version = parts ? kTrialSnapshotClassVersion : s.controllers > 1 ? 4 : 3;
  std::ostringstream out(std::ios::binary);
  {
    OutArchive ar(out, OutArchive::Options::LittleEndian());
    ar(version);  // where cereal writes a class version, the first time the class occurs
    save_trial_snapshot(ar, s, version);
  }
  return std::move(out).str();
}

TrialSnapshot decode_payload(std::string_view payload, const std::string& source, bool* migrated) {
  ByteView bytes(payload);
  LoadContext context{&source, &bytes};
  auto refuse = [&](const std::string& what) {
    throw InputError(fmt::format("{}: corrupt {}: {}", source, context.kind, what));
  };
  // The first byte is cereal's endianness flag; erl2d writes little-endian (1) only.
  if (payload.empty() || payload[0] != 1) refuse("the payload does not start with the little-endian portable-binary flag");
  std::istream in(&bytes);
  TrialSnapshot s;
  try {
    ReadingArchive ar(context, in);
    load_trial_snapshot(ar, s, get<std::uint32_t>(ar));
  } catch (const cereal::Exception& e) {
    refuse(fmt::format("the payload ends early ({})", e.what()));
  }
  if (bytes.remaining() != 0)
    refuse(fmt::format("the payload goes on for {} bytes after the snapshot's end", bytes.remaining()));
  if (migrated) *migrated = context.migrated;
  return s;
}

}  // namespace erl2d::io
