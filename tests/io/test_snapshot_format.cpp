#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>

#include "core/build_info.h"
#include "core/error.h"
#include "core/hash.h"
#include "io/snapshot_format.h"
#include "io/snapshot_limits.h"
#include "io/snapshot_payload.h"
#include "io/io_test_support.h"
#include "runfolder/csv_table.h"

using namespace erl2d;
using Catch::Contains;

namespace {

const std::string kSnapshotName = "mem/snapshot.bin";

// The InputError message f throws (a test failure when it throws nothing or something else).
std::string snapshot_input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    FAIL("expected an InputError, got: " << e.what());
  }
  FAIL("expected an InputError, nothing was thrown");
  return {};
}

std::string decode_error(const std::string& bytes) {
  return snapshot_input_error([&] { io::decode_snapshot(bytes, kSnapshotName); });
}

void put_u64(std::string& bytes, std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}
std::uint64_t get_u64(const std::string& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
  return v;
}

// Offset of the population count in a payload: endianness flag (1), TrialSnapshot class
// version (4), config text (8 + n), config hash (8), trial (4), seed (8), next generation (4),
// next id (8); docs/snapshots.md.
std::size_t population_count_offset(const io::TrialSnapshot& s) { return 1 + 4 + 8 + s.config_toml.size() + 32; }

}  // namespace

TEST_CASE("a snapshot survives encode and decode bit for bit", "[io][snapshot]") {
  const io::TrialSnapshot s = io_test::make_snapshot();
  const std::string bytes = io::encode_snapshot(s);
  io::SnapshotInfo info;
  const io::TrialSnapshot back = io::decode_snapshot(bytes, kSnapshotName, &info);
  CHECK(back == s);
  CHECK(io::encode_snapshot(back) == bytes);
  CHECK(std::isnan(back.population[2].fitness));
  CHECK(std::signbit(back.population[1].fitness));
  CHECK(back.learners[0].learner.adam.step > 0);  // the trained one kept its optimiser state
  CHECK(rl::hash_learner_state(back.learners[0].learner) == rl::hash_learner_state(s.learners[0].learner));

  CHECK(info.format_version == io::kSnapshotFormatVersion);
  CHECK(info.erl2d_version == build::kVersion);
  CHECK(info.fingerprint == io::build_fingerprint());
  CHECK(info.config_hash == s.config_hash);
  CHECK(info.header_bytes + info.payload_bytes == bytes.size());
  CHECK(bytes.substr(0, 8) == "ERL2DSNP");
  CHECK(io::build_fingerprint().find(build::kCompiler) == 0);
}

TEST_CASE("the same snapshot always gives the same bytes", "[io][snapshot]") {
  const io::TrialSnapshot a = io_test::make_snapshot(), b = io_test::make_snapshot();
  CHECK(io::encode_snapshot(a) == io::encode_snapshot(b));
  CHECK(io::encode_payload(a)[0] == 1);  // little-endian flag, whatever the host
  io::TrialSnapshot empty;
  CHECK(io::decode_snapshot(io::encode_snapshot(empty), kSnapshotName) == empty);
}

TEST_CASE("snapshot equality sees any changed bit", "[io][snapshot]") {
  const io::TrialSnapshot s = io_test::make_snapshot();
  auto changed = [&](const std::function<void(io::TrialSnapshot&)>& edit) {
    io::TrialSnapshot t = s;
    edit(t);
    return !(t == s) && io::encode_snapshot(t) != io::encode_snapshot(s);
  };
  CHECK(s == io::TrialSnapshot(s));
  CHECK(changed([](io::TrialSnapshot& t) { t.population[1].fitness = 0.0; }));  // was -0.0
  CHECK(changed([](io::TrialSnapshot& t) { t.population[0].morphology.root.geoms[0].line += 1; }));
  CHECK(changed([](io::TrialSnapshot& t) { t.population[0].morphology.source = "elsewhere.xml"; }));
  CHECK(changed([](io::TrialSnapshot& t) {
    float& w = t.learners[1].learner.policy.critic.layers[1].weight(3, 5);
    w = std::bit_cast<float>(std::bit_cast<std::uint32_t>(w) ^ 1u);
  }));
  CHECK(changed([](io::TrialSnapshot& t) { t.learners[2].learner.minibatch_stream.counter += 1; }));
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_rows.push_back({.generation = 1, .individual = 4, .morphology_file = {}}); }));
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_rows[0].last_return = 0.0; }));  // was -0.0
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_rows[1].morphology_file += "x"; }));
  CHECK(changed([](io::TrialSnapshot& t) { t.next_id += 1; }));
  CHECK(changed([](io::TrialSnapshot& t) { t.episode_rows[1].final_x = 0.0f; }));  // was -0.0
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_episodes[1][0].final_x = 2.5000002f; }));
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_episodes[0][1].final_x = 0.0f; }));  // was -0.0
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_episodes[2].push_back({}); }));
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_episodes.clear(); }));
  CHECK(changed([](io::TrialSnapshot& t) { t.generation_episodes[1][0].failure = "physics: y"; }));
  CHECK(changed([](io::TrialSnapshot& t) { t.failure_rows[0].reason = "physics"; }));
}

TEST_CASE("empty and truncated snapshots are refused", "[io][snapshot][corrupt]") {
  const std::string bytes = io::encode_snapshot(io_test::make_snapshot());
  CHECK_THAT(decode_error(""), Contains(kSnapshotName + ": empty snapshot file (0 bytes)"));
  CHECK_THAT(decode_error(bytes.substr(0, 5)), Contains("truncated snapshot: the file holds only 5 bytes"));
  CHECK_THAT(decode_error(bytes.substr(0, 20)), Contains("truncated snapshot: the file ends (20 bytes) inside the header"));
  CHECK_THAT(decode_error(bytes.substr(0, bytes.size() - 1)),
             Contains("truncated snapshot: the header promises") && Contains("the file holds"));
  // Every cut point gives an InputError, never a crash.
  const io::SnapshotInfo info = io::read_snapshot_header(bytes, kSnapshotName);
  for (std::size_t n = 0; n < bytes.size(); n += n < info.header_bytes + 64 ? 1 : 997)
    CHECK_THAT(decode_error(bytes.substr(0, n)), Contains(kSnapshotName + ":"));
}

TEST_CASE("a flipped byte anywhere is caught", "[io][snapshot][corrupt]") {
  const std::string bytes = io::encode_snapshot(io_test::make_snapshot());
  const io::SnapshotInfo info = io::read_snapshot_header(bytes, kSnapshotName);
  std::string payload_flip = bytes;
  payload_flip[info.header_bytes + info.payload_bytes / 2] ^= 0x10;
  CHECK_THAT(decode_error(payload_flip), Contains("corrupt snapshot: the payload checksum is"));
  std::string header_flip = bytes;
  header_flip[20] ^= 0x01;  // inside the erl2d version string
  CHECK_THAT(decode_error(header_flip), Contains("corrupt snapshot: the header checksum does not match"));
  for (std::size_t i = 0; i < bytes.size(); i += i < info.header_bytes ? 1 : 503) {
    std::string b = bytes;
    b[i] ^= 0x40;
    CHECK_THAT(decode_error(b), Contains(kSnapshotName + ":"));
  }
}

TEST_CASE("a file that is not a snapshot, or is from a newer format, is refused", "[io][snapshot][corrupt]") {
  const std::string bytes = io::encode_snapshot(io_test::make_snapshot());
  std::string magic = bytes;
  magic[7] = 'Q';
  CHECK_THAT(decode_error(magic), Contains("not an erl2d snapshot: the file does not start with \"ERL2DSNP\""));
  CHECK_THAT(decode_error("<mujoco model=\"x\"/>\n"), Contains("not an erl2d snapshot"));
  std::string newer = bytes;
  newer[8] = 2;  // format version (u32 after the magic)
  CHECK_THAT(decode_error(newer), Contains("written by a newer erl2d (snapshot format 2, this build reads up to format 1)"));
}

TEST_CASE("a class version newer than this build knows is refused", "[io][snapshot][corrupt]") {
  const io::TrialSnapshot s = io_test::make_snapshot();
  std::string payload = io::encode_payload(s);
  // TrialSnapshot's class version: 3 for one controller per body (4 only for several).
  REQUIRE(payload.substr(1, 4) == std::string("\x03\x00\x00\x00", 4));
  payload[1] = 6;
  CHECK_THAT(decode_error(io::frame_payload(payload, s.config_hash)),
             Contains(kSnapshotName + ": this snapshot was written by a newer erl2d (TrialSnapshot is at version 6, this "
                                "build reads up to version 5)"));
}

namespace {

// A u64 length and the bytes: how payloads before version 3 held each CSV file's text.
std::string length_prefixed(const std::string& text) {
  std::string out(8, '\0');
  const std::uint64_t n = text.size();
  std::memcpy(out.data(), &n, 8);  // little-endian on every host erl2d runs on (checked by the format tests)
  return out + text;
}

// The payload of `s` up to its results, as every version writes it: version 3 with no rows and
// no generation in progress, less its tail (three empty row lists and the empty list of the
// generation in progress: four u64 counts).
std::string payload_before_results(io::TrialSnapshot s) {
  s.generation_rows.clear();
  s.episode_rows.clear();
  s.failure_rows.clear();
  s.generation_episodes.clear();
  std::string p = io::encode_payload(s);
  p.resize(p.size() - 4 * 8);
  return p;
}

}  // namespace

TEST_CASE("a version-1 snapshot (before episodes.csv) is still read, as one between generations",
          "[io][snapshot]") {
  io::TrialSnapshot s = io_test::make_snapshot();
  s.episode_rows.clear();
  s.failure_rows.clear();
  s.generation_episodes.clear();
  // Version 1 ends in generations.csv's text.
  std::string v1 = payload_before_results(s) + length_prefixed(runfolder::table_text(s.generation_rows));
  v1[1] = 1;
  const io::TrialSnapshot read = io::decode_payload(v1, kSnapshotName);
  CHECK(read == s);
}

TEST_CASE("a version-2 snapshot (results as CSV text) is read into the same rows", "[io][snapshot]") {
  const io::TrialSnapshot s = io_test::make_snapshot();
  std::string v2 = payload_before_results(s) + length_prefixed(runfolder::table_text(s.generation_rows)) +
                   length_prefixed(runfolder::table_text(s.episode_rows)) +
                   length_prefixed(runfolder::table_text(s.failure_rows));
  // The generation in progress, as version 3 writes it: the last part of the payload.
  const std::string v3 = io::encode_payload(s);
  io::TrialSnapshot no_progress = s;
  no_progress.generation_episodes.clear();
  const std::string v3_no_progress = io::encode_payload(no_progress);
  v2 += v3.substr(v3_no_progress.size() - 8);
  v2[1] = 2;
  const io::TrialSnapshot read = io::decode_payload(v2, kSnapshotName);
  CHECK(read == s);  // NaN signs and -0 included: the text says them
  CHECK(io::encode_payload(read) == v3);
  // A bad row in the old text is refused naming the file it stood for.
  std::string bad = payload_before_results(s) + length_prefixed("generation,individual\n0,0\n");
  bad[1] = 1;
  CHECK_THAT(snapshot_input_error([&] { io::decode_payload(bad, kSnapshotName); }),
             Contains(kSnapshotName + ": corrupt snapshot: the text of generations.csv it holds: generations.csv:1: header "
                                "is 'generation,individual'"));
  // Text of builds that did not refuse infinities yet still reads; empty text is no rows.
  io::TrialSnapshot grown = s;
  grown.episode_rows[0].final_x = std::numeric_limits<float>::infinity();
  grown.generation_episodes.clear();
  std::string with_inf = payload_before_results(grown) + length_prefixed(runfolder::table_text(grown.generation_rows)) +
                         length_prefixed(runfolder::table_text(grown.episode_rows)) + length_prefixed("");
  with_inf += std::string(8, '\0');  // no generation in progress
  with_inf[1] = 2;
  const io::TrialSnapshot read_inf = io::decode_payload(with_inf, kSnapshotName);
  CHECK(std::isinf(read_inf.episode_rows.at(0).final_x));
  CHECK(read_inf.failure_rows.empty());
}

TEST_CASE("absurd lengths are refused before anything is allocated", "[io][snapshot][corrupt]") {
  const io::TrialSnapshot s = io_test::make_snapshot();
  const std::string payload = io::encode_payload(s);
  auto with = [&](std::size_t at, std::uint64_t v) {
    std::string p = payload;
    put_u64(p, at, v);
    return decode_error(io::frame_payload(p, s.config_hash));
  };
  // An InputError naming the cap (not std::bad_alloc or std::length_error) shows the count was
  // checked before the vector was sized.
  const std::size_t pop = population_count_offset(s);
  REQUIRE(get_u64(payload, pop) == s.population.size());
  CHECK_THAT(with(pop, 1ull << 60), Contains("the population says 1152921504606846976 elements, over the limit of 16777216"));
  CHECK_THAT(with(pop, 1ull << 23), Contains("the population says 8388608 elements of at least 64 bytes each, but only"));
  CHECK_THAT(with(5, 1ull << 60), Contains("the config text says 1152921504606846976 bytes, over the limit of 67108864"));
  CHECK_THAT(with(5, payload.size()), Contains("the config text says") && Contains("payload bytes remain"));

  // The first weight matrix: rows, cols as two u64 (64 x 24 for the default hidden width).
  const auto& w = s.learners[0].learner.policy.actor.layers[0].weight;
  std::string dims(16, '\0');
  put_u64(dims, 0, static_cast<std::uint64_t>(w.rows()));
  put_u64(dims, 8, static_cast<std::uint64_t>(w.cols()));
  const std::size_t at = payload.find(dims);
  REQUIRE(at != std::string::npos);
  CHECK_THAT(with(at, 1ull << 40), Contains("a weight matrix is 1099511627776 x 24, over the limit of 65536 per dimension"));
  std::string square = payload;
  put_u64(square, at, 65536);
  put_u64(square, at + 8, 65536);
  CHECK_THAT(decode_error(io::frame_payload(square, s.config_hash)),
             Contains("a weight matrix is 65536 x 65536, but only") && Contains("payload bytes remain"));
}

TEST_CASE("too deep or too large body trees are refused", "[io][snapshot][corrupt]") {
  io::TrialSnapshot s;
  morph::Body* b = &s.population.emplace_back().morphology.root;
  for (int level = 1; level < io::kMaxTreeDepth; ++level) b = &b->children.emplace_back();
  CHECK(io::decode_snapshot(io::encode_snapshot(s), kSnapshotName) == s);  // exactly at the depth limit
  b->children.emplace_back();
  CHECK_THAT(decode_error(io::encode_snapshot(s)), Contains("a body tree nests deeper than the limit of 1024 levels"));

  io::TrialSnapshot wide;
  wide.population.emplace_back().morphology.root.children.resize(io::kMaxBodies);  // root + 65536 children
  CHECK_THAT(decode_error(io::encode_snapshot(wide)), Contains("a morphology has more than the limit of 65536 bodies"));
}

TEST_CASE("inconsistent snapshots are refused", "[io][snapshot][corrupt]") {
  io::TrialSnapshot s = io_test::make_snapshot();
  std::string payload = io::encode_payload(s);
  CHECK_THAT(decode_error(io::frame_payload(payload, s.config_hash + 1)),
             Contains("the header's config hash") && Contains("differs from the payload's"));
  CHECK_THAT(decode_error(io::frame_payload(payload + "x", s.config_hash)),
             Contains("the payload goes on for 1 bytes after the snapshot's end"));

  io::TrialSnapshot shapes = s;
  shapes.learners[1].learner.adam.m.critic.layers[0].bias.resize(3);
  CHECK_THAT(decode_error(io::encode_snapshot(shapes)),
             Contains("a learner's Adam moments differ in shape from its parameters"));

  io::TrialSnapshot order = s;
  std::swap(order.learners[0], order.learners[1]);
  CHECK_THROWS_AS(io::encode_snapshot(order), std::invalid_argument);
}

TEST_CASE("a snapshot from another build is read, and says which build wrote it", "[io][snapshot]") {
  const io::TrialSnapshot s = io_test::make_snapshot();
  const std::string payload = io::encode_payload(s);
  // The header written byte by byte as docs/snapshots.md describes it, with another fingerprint.
  std::string file = "ERL2DSNP";
  auto u32 = [&](std::uint32_t v) { for (int i = 0; i < 4; ++i) file += static_cast<char>((v >> (8 * i)) & 0xFF); };
  auto u64 = [&](std::uint64_t v) { for (int i = 0; i < 8; ++i) file += static_cast<char>((v >> (8 * i)) & 0xFF); };
  auto str = [&](const std::string& t) { u32(static_cast<std::uint32_t>(t.size())); file += t; };
  auto fnv = [](std::string_view b) { Hasher h; h.bytes(b.data(), b.size()); return h.value(); };
  u32(1);
  str("9.9.9");
  str("Clang 99.0.0; -O2 -ffp-contract=off");
  u64(s.config_hash);
  u64(payload.size());
  u64(fnv(payload));
  u64(fnv(file));
  file += payload;
  io::SnapshotInfo info;
  CHECK(io::decode_snapshot(file, kSnapshotName, &info) == s);
  CHECK(info.erl2d_version == "9.9.9");
  CHECK(info.fingerprint == "Clang 99.0.0; -O2 -ffp-contract=off");
  CHECK(info.fingerprint != io::build_fingerprint());
  CHECK(file.substr(info.header_bytes) == payload);
  CHECK(io::frame_payload(payload, s.config_hash) == io::encode_snapshot(s));
}
