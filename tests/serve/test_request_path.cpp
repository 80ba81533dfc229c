// erl2d serve's routes: every page it serves has a route, and no path a client can send names a
// file outside the run folders (segments are indices and fixed names, never paths).
#include <catch2/catch.hpp>

#include "serve/request_path.h"

using erl2d::serve::Page;
using erl2d::serve::route_of;

TEST_CASE("serve routes its pages by index and fixed names", "[serve]") {
  CHECK(route_of("/")->page == Page::kOverview);
  CHECK(route_of("/compare")->page == Page::kCompare);
  CHECK(route_of("/events")->page == Page::kEvents);
  CHECK(route_of("/app.js")->page == Page::kScript);
  const auto trial = route_of("/trial/2/13");
  REQUIRE(trial);
  CHECK(trial->page == Page::kTrial);
  CHECK(trial->run == 2);
  CHECK(trial->trial == 13);
  const auto replay = route_of("/trial/0/1/replay/19.svg");
  REQUIRE(replay);
  CHECK(replay->page == Page::kReplay);
  CHECK(replay->generation == 19);
  CHECK(route_of("/trial/0/1/sheet/0.svg")->page == Page::kSheet);
  CHECK(route_of("/trial/0/1/best.svg")->page == Page::kBestBody);
  CHECK(route_of("/trial/0/1/report_lineage.svg")->name == "report_lineage");
  CHECK(route_of("/trial/0/1/file/generations.csv")->name == "generations.csv");
  CHECK(route_of("/compare/report_fitness.pdf")->extension == "pdf");
  CHECK(route_of("/compare/report_table.csv")->page == Page::kCompareFile);
  CHECK(route_of("/live/trial/0/1")->page == Page::kLiveTrial);
  CHECK(route_of("/live/overview")->page == Page::kLiveOverview);
}

TEST_CASE("serve routes no path that could name another file", "[serve]") {
  for (const char* p : {"", "//", "/trial", "/trial/0", "/trial/00/1", "/trial/-1/0", "/trial/0/1x",
                        "/trial/0/0/file/../../etc/passwd", "/trial/0/0/file/..", "/trial/0/0/file/.",
                        "/trial/0/0/file/%2e%2e", "/trial/0/0/file/snapshot.bin", "/trial/0/0/file/generations.csv/",
                        "/trial/0/0/file/generations.csv/..", "/trial/0/0/file//etc/passwd", "/etc/passwd",
                        "/trial/0/0/file/C:\\boot.ini", "/trial/0/0/sheet/1.png", "/trial/0/0/sheet/01.svg",
                        "/trial/0/0/replay/99999999.svg", "/compare/report_fitness.exe", "/compare/../run.json",
                        "/compare/report_curves.svg", "/trial/0/0/report_other.svg", "/trial/0/0/file/config.toml\n",
                        "/live/trial/0/0/x", "/app.js/", "http://x/", "/trial/0/0/file/%00", "/\xff"})
    CHECK_FALSE(route_of(p).has_value());
}
