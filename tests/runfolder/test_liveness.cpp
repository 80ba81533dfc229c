// trial_KK/liveness.json: written as documented, read back exactly, refused with the key named.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "runfolder/liveness.h"
#include "support/input_error.h"

namespace rf = erl2d::runfolder;

TEST_CASE("a liveness record reads back to itself and names a bad key", "[runfolder]") {
  rf::Liveness l;
  l.host = "node3";
  l.pid = 4711;
  l.started_utc = "2026-12-25T10:00:00Z";
  l.heartbeat_utc = "2026-12-25T10:03:12Z";
  l.heartbeat_unix_ms = 1798192992000;
  l.interval_s = 2;
  const std::string text = rf::liveness_json(l);
  CHECK(text.find("\"format\": \"erl2d liveness\"") != std::string::npos);
  const rf::Liveness back = rf::parse_liveness(text, "liveness.json");
  CHECK(rf::liveness_json(back) == text);
  CHECK(back.pid == 4711);
  CHECK(back.failed.empty());
  std::string bad = text;
  bad.replace(bad.find("4711"), 4, "-3");
  CHECK(erl2d::test::input_error([&] { rf::parse_liveness(bad, "x/liveness.json"); }) ==
        "x/liveness.json:5: key \"pid\" must be an integer >= 1, not -3");
  CHECK_THROWS_AS(rf::parse_liveness("{\"format\": \"erl2d liveness\", \"version\": 2}", "l.json"), erl2d::InputError);
}

TEST_CASE("a heartbeat older than five intervals is stale", "[runfolder]") {
  rf::Liveness l;
  l.heartbeat_unix_ms = 1'000'000;
  l.interval_s = 2;
  CHECK_FALSE(rf::heartbeat_stale(l, 1'000'000 + 10'000));
  CHECK(rf::heartbeat_stale(l, 1'000'000 + 10'001));
}
