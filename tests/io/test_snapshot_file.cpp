#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "io/io_test_support.h"
#include "io/snapshot_file.h"
#include "io/snapshot_format.h"
#include "support/files.h"
#include "support/skip.h"

using namespace erl2d;
using Catch::Contains;
using erl2d::test::slurp;
using erl2d::test::spit;
namespace fs = std::filesystem;

namespace {

// A second snapshot, one generation on from make_snapshot().
io::TrialSnapshot later(io::TrialSnapshot s) {
  s.next_generation += 1;
  s.generation_rows.push_back({.generation = 1, .individual = 4, .morphology_file = {}});
  return s;
}

}  // namespace

TEST_CASE("save, load and save again give byte-identical files", "[io][snapshot][file]") {
  const std::string dir = io_test::scratch_dir("roundtrip");
  const io::TrialSnapshot s = io_test::make_snapshot();
  CHECK_FALSE(io::has_snapshot(dir));
  io::save_snapshot(dir, s);
  CHECK(io::has_snapshot(dir));
  const std::string first = slurp(io::snapshot_path(dir));
  CHECK(first == io::encode_snapshot(s));

  const io::LoadedSnapshot loaded = io::load_latest_snapshot(dir);
  CHECK(loaded.snapshot == s);
  CHECK(loaded.path == io::snapshot_path(dir));
  CHECK(loaded.warning.empty());
  CHECK(loaded.info.fingerprint == io::build_fingerprint());

  const std::string again = io_test::scratch_dir("roundtrip_again");
  io::save_snapshot(again, loaded.snapshot);
  CHECK(slurp(io::snapshot_path(again)) == first);
  CHECK_FALSE(fs::exists(fs::path(dir) / io::kSnapshotTempFile));
}

TEST_CASE("each save keeps the one before as snapshot.prev.bin", "[io][snapshot][file]") {
  const std::string dir = io_test::scratch_dir("rotate");
  const io::TrialSnapshot a = io_test::make_snapshot(), b = later(a), c = later(b);
  io::save_snapshot(dir, a);
  CHECK_FALSE(fs::exists(io::previous_snapshot_path(dir)));
  io::save_snapshot(dir, b);
  CHECK(slurp(io::previous_snapshot_path(dir)) == io::encode_snapshot(a));
  io::save_snapshot(dir, c);
  CHECK(slurp(io::previous_snapshot_path(dir)) == io::encode_snapshot(b));
  CHECK(io::load_latest_snapshot(dir).snapshot == c);
}

TEST_CASE("a bad snapshot.bin falls back to snapshot.prev.bin with a warning", "[io][snapshot][file]") {
  const std::string dir = io_test::scratch_dir("fallback");
  const io::TrialSnapshot a = io_test::make_snapshot(), b = later(a);
  io::save_snapshot(dir, a);
  io::save_snapshot(dir, b);
  const std::string current = io::snapshot_path(dir);
  const std::string good = slurp(current);

  SECTION("a flipped byte") {
    std::string bad = good;
    bad[bad.size() - 3] ^= 0x01;
    spit(current, bad);
    const io::LoadedSnapshot l = io::load_latest_snapshot(dir);
    CHECK(l.snapshot == a);
    CHECK(l.path == io::previous_snapshot_path(dir));
    CHECK_THAT(l.warning, Contains(current + ": corrupt snapshot: the payload checksum is") &&
                              Contains("resuming from the previous snapshot " + io::previous_snapshot_path(dir)));
  }
  SECTION("truncated") {
    spit(current, good.substr(0, good.size() / 2));
    CHECK_THAT(io::load_latest_snapshot(dir).warning, Contains(current + ": truncated snapshot"));
  }
  SECTION("zero length") {
    spit(current, "");
    CHECK_THAT(io::load_latest_snapshot(dir).warning, Contains(current + ": empty snapshot file (0 bytes)"));
  }
  SECTION("missing (killed between the two renames)") {
    fs::remove(current);
    CHECK(io::has_snapshot(dir));
    const io::LoadedSnapshot l = io::load_latest_snapshot(dir);
    CHECK(l.snapshot == a);
    CHECK_THAT(l.warning, Contains(current + ": no such snapshot"));
  }
  SECTION("both bad") {
    spit(current, "garbage");
    spit(io::previous_snapshot_path(dir), good.substr(0, 100));
    try {
      io::load_latest_snapshot(dir);
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Contains(dir + ": no usable snapshot: " + current + ": not an erl2d snapshot") &&
                               Contains(io::previous_snapshot_path(dir) + ": truncated snapshot"));
    }
  }
}

TEST_CASE("a folder without snapshots is refused by name", "[io][snapshot][file]") {
  const std::string dir = io_test::scratch_dir("none");
  CHECK_FALSE(io::has_snapshot(dir));
  CHECK_THROWS_WITH(io::load_latest_snapshot(dir),
                    Contains(dir + ": no snapshot here (neither snapshot.bin nor snapshot.prev.bin exists)"));
  CHECK_THROWS_AS(io::read_snapshot_file(dir + "/nothing.bin"), InputError);
}

TEST_CASE("a failed write leaves the last good snapshot intact", "[io][snapshot][file]") {
  const io::TrialSnapshot a = io_test::make_snapshot(), b = later(a);
  auto expect_failure = [](const std::string& dir, const io::TrialSnapshot& s, const std::string& what) {
    try {
      io::save_snapshot(dir, s);
      FAIL("no error");
    } catch (const RuntimeError& e) {
      CHECK_THAT(e.what(), Contains(io::snapshot_path(dir) + ": cannot write (") && Contains(what) &&
                               Contains("the last good snapshot is intact"));
    }
  };

  SECTION("the temporary cannot be created (a folder is in its way)") {
    const std::string dir = io_test::scratch_dir("fail_open");
    io::save_snapshot(dir, a);
    fs::create_directory(fs::path(dir) / io::kSnapshotTempFile);
    expect_failure(dir, b, "open failed: Is a directory");
    CHECK(io::load_latest_snapshot(dir).snapshot == a);
    CHECK(io::load_latest_snapshot(dir).warning.empty());
  }
  SECTION("the old snapshot cannot be moved aside (a folder is in its way)") {
    const std::string dir = io_test::scratch_dir("fail_rotate");
    io::save_snapshot(dir, a);
    fs::create_directories(fs::path(io::previous_snapshot_path(dir)) / "occupied");
    expect_failure(dir, b, "rename to " + io::previous_snapshot_path(dir) + " failed: Is a directory");
    CHECK(io::load_latest_snapshot(dir).snapshot == a);
    CHECK_FALSE(fs::exists(fs::path(dir) / io::kSnapshotTempFile));
  }
  SECTION("the folder is a regular file") {
    const std::string dir = io_test::scratch_dir("fail_notdir");
    spit(dir + "/plain", "x");
    expect_failure(dir + "/plain", a, "open failed: Not a directory");
  }
  SECTION("the folder is not writable") {
    if (::geteuid() == 0) ERL2D_SKIP("running as root, which may write into read-only folders");
    const std::string dir = io_test::scratch_dir("fail_readonly");
    io::save_snapshot(dir, a);
    ::chmod(dir.c_str(), 0555);
    expect_failure(dir, b, "Permission denied");
    ::chmod(dir.c_str(), 0755);
    CHECK(io::load_latest_snapshot(dir).snapshot == a);
  }
}
