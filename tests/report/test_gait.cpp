// The report's gait of the best agents (report/gait_summary.h, gait_table.h, gait_figure.h):
// hand-computed numbers on a fixture whose generations.csv has the gait columns
// (tests/data/report/run_gait: run_erl's rows, the best agents' gait chosen, every other row's
// far off), and runs made before the gait measures, whose report is what it always was.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "report/gait_figure.h"
#include "report/gait_summary.h"
#include "report/gait_table.h"
#include "report/report_csv.h"
#include "report/report_markdown.h"
#include "report_fixtures.h"
#include "support/files.h"
#include "support/run_cli.h"

using erl2d::test::fresh_dir;
using erl2d::test::report_data;
using erl2d::test::run_cli;
using erl2d::test::slurp;
using erl2d::test::summarize;
namespace report = erl2d::report;
namespace fs = std::filesystem;
using Catch::Detail::Approx;

namespace {

const char* const kGaitTable =
    "| Method | Trials | Generations | Torso height (m) | Torso contact | Upright | Falls | Terminations |\n"
    "|---|---:|---:|---:|---:|---:|---:|---:|\n"
    "| erl | 2 | 3 | 0.600 ± 0.141 | 0.150 ± 0.141 | 0.850 ± 0.141 | 2.000 ± 1.414 | 1.000 ± 1.414 |\n";

// The 4-byte big-endian integer at `at` of a PNG (its IHDR width at 16, height at 20).
std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(s[at + i]);
  return v;
}

}  // namespace

TEST_CASE("the gait of the final best agents: mean and sample std over trials, hand-computed", "[report][gait]") {
  const report::Summary s = summarize({report_data("run_gait")});
  const report::GaitSummary g = report::gait_summary(s);
  REQUIRE(g.methods.size() == 1);
  CHECK(g.unmeasured.empty());
  CHECK(g.notes.empty());
  const report::MethodGait& m = g.methods[0];
  CHECK(m.method == "erl");
  CHECK(m.trials == std::vector<int>{0, 1});
  REQUIRE(m.finals.size() == 2);
  CHECK(m.finals[0].individual == 5);  // Table 2.1's best agents (fitness 4 and 5), not the others' gait
  CHECK(m.finals[1].individual == 3);
  CHECK(m.final.torso_height.mean == Approx(0.6));
  CHECK(m.final.torso_height.std == Approx(std::sqrt(0.02)));
  CHECK(m.final.torso_height.n == 2);
  CHECK(m.final.torso_contact.mean == Approx(0.15));
  CHECK(m.final.upright.mean == Approx(0.85));
  CHECK(m.final.upright.min == Approx(0.75));
  CHECK(m.final.upright.max == Approx(0.95));
  CHECK(m.final.falls.mean == Approx(2));
  CHECK(m.final.falls.std == Approx(std::sqrt(2.0)));
  CHECK(m.final.terminations.mean == Approx(1));
  // Per generation: generation 1 of trial 0 is a fitness tie (individuals 1 and 4): the lower id's gait.
  REQUIRE(m.curve.size() == 3);
  CHECK(m.curve[0].stats.upright.mean == Approx(0.25));
  CHECK(m.curve[1].stats.upright.mean == Approx(0.45));
  CHECK(m.curve[1].stats.torso_height.mean == Approx(0.425));
  CHECK(m.curve[2].stats.upright.mean == Approx(0.85));
  CHECK(m.curve[2].stats.upright.n == 2);

  CHECK(report::gait_table_markdown(g) == kGaitTable);
  CHECK(report::gait_per_trial_markdown(g) ==
        "| Method | Trial | Generation | Best individual | Torso height (m) | Torso contact | Upright | Falls | "
        "Terminations |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n"
        "| erl | 0 | 2 | 5 | 0.500 | 0.250 | 0.750 | 1 | 0 |\n"
        "| erl | 1 | 2 | 3 | 0.700 | 0.050 | 0.950 | 3 | 2 |\n");
  const std::string md = report::report_markdown(s, {{"runs/g"}, 2, "r.svg", "f.svg", "", "", "", "report_gait.svg"}, g);
  CHECK(md.find("\n## Gait of the final best agents\n\n" + std::string(kGaitTable)) != std::string::npos);
  CHECK(md.find("| erl | 1 | 2 | 3 | 0.700 | 0.050 | 0.950 | 3 | 2 |\n") != std::string::npos);
  CHECK(md.find("](report_gait.svg)") != std::string::npos);
}

TEST_CASE("runs made before the gait measures report exactly what they did", "[report][gait]") {
  const report::Summary s = summarize({report_data("run_erl"), report_data("run_rl")});
  const report::GaitSummary g = report::gait_summary(s);
  CHECK(g.methods.empty());
  CHECK(g.unmeasured == std::vector<std::string>{"erl", "rl-only"});
  CHECK(g.notes.empty());
  CHECK(report::gait_table_markdown(g).empty());
  const report::ReportSources src{{"runs/a"}, 4, "report_return.svg", "report_fitness.svg", "p.svg", "b.svg", "l.svg",
                                  ""};
  const std::string md = report::report_markdown(s, src, g);
  CHECK(md == report::report_markdown(s, src));
  CHECK(md.find("Gait") == std::string::npos);
  CHECK(md.find("gait") == std::string::npos);
  CHECK(report::table_csv(s, g) == report::table_csv(s));
  CHECK(report::curves_csv(s, g) == report::curves_csv(s));
}

TEST_CASE("a group without gait measures beside one with them: left out of the gait, with a note",
          "[report][gait][csv]") {
  const report::Summary s = summarize({report_data("run_gait"), report_data("run_rl")});
  const report::GaitSummary g = report::gait_summary(s);
  REQUIRE(g.methods.size() == 1);
  CHECK(g.unmeasured == std::vector<std::string>{"rl-only"});
  REQUIRE(g.notes.size() == 1);
  CHECK(g.notes[0].rfind("rl-only: gait not measured", 0) == 0);
  CHECK(report::table_csv(s, g) ==
        "label,method,trials,generations,quantity,mean,std,n,min,max\n"
        "erl,erl,2,3,fitness,4.5,0.7071067811865476,2,4,5\n"
        "erl,erl,2,3,last_return,37.5,3.5355339059327378,2,35,40\n"
        "erl,erl,2,3,torso_height,0.6,0.14142135623730948,2,0.5,0.7\n"
        "erl,erl,2,3,torso_contact,0.15,0.1414213562373095,2,0.05,0.25\n"
        "erl,erl,2,3,upright,0.85,0.14142135623730948,2,0.75,0.95\n"
        "erl,erl,2,3,falls,2,1.4142135623730951,2,1,3\n"
        "erl,erl,2,3,terminations,1,1.4142135623730951,2,0,2\n"
        "rl-only,rl-only,2,3,fitness,0.75,0.3535533905932738,2,0.5,1\n"
        "rl-only,rl-only,2,3,last_return,3,1.4142135623730951,2,2,4\n");
  const std::string curves = report::curves_csv(s, g);
  CHECK(curves.find("\nerl,1,torso_height,0.42500000000000004,0.03535533905932737,2,0.4,0.45\n") != std::string::npos);
  CHECK(curves.find("\nerl,0,upright,0.25,0.07071067811865474,2,0.2,0.3\n") != std::string::npos);
  CHECK(curves.find("rl-only,0,torso_height") == std::string::npos);
  // 2 methods x 3 generations x 2 quantities, erl's 3 generations x 5 gait quantities, the header.
  CHECK(std::count(curves.begin(), curves.end(), '\n') == 1 + 12 + 15);
}

TEST_CASE("the gait figure: both plots, the measured groups, the same bytes each time", "[report][gait]") {
  const report::GaitSummary g = report::gait_summary(summarize({report_data("run_gait"), report_data("run_rl")}));
  const report::Figure f = report::gait_figure(g);
  CHECK(f.name == "report_gait");
  const std::string svg = report::figure_svg(f);
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  CHECK(svg.find(">Best agent's torso height per generation</text>") != std::string::npos);
  CHECK(svg.find(">Best agent's upright fraction per generation</text>") != std::string::npos);
  CHECK(svg.find(">erl (2)</text>") != std::string::npos);
  CHECK(svg.find(">rl-only (") == std::string::npos);  // not measured: not drawn
  CHECK(svg.find(">1.0</text>") != std::string::npos);  // the upright axis ends at 1
  CHECK(svg.find("nan") == std::string::npos);
  CHECK(svg == report::figure_svg(report::gait_figure(g)));
}

TEST_CASE("erl2d report prints the gait table and writes the gait figure, old runs get neither", "[report][cli][gait]") {
  const fs::path out = fresh_dir("report_gait");
  const auto r = run_cli("report tests/data/report/run_gait tests/data/report/run_rl -o " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find(kGaitTable) != std::string::npos);
  CHECK(r.output.find("note: rl-only: gait not measured") != std::string::npos);
  CHECK(r.output.find(report::kGaitNotMeasured) == std::string::npos);
  CHECK(slurp(out / "report.md").find(kGaitTable) != std::string::npos);
  CHECK(slurp(out / "report_table.csv").find("\nerl,erl,2,3,upright,0.85,") != std::string::npos);
  CHECK(slurp(out / "report_gait.svg").rfind("<svg", 0) == 0);
  const std::string png = slurp(out / "report_gait.png");
  REQUIRE(png.size() > 24);
  CHECK(png.substr(1, 3) == "PNG");
  CHECK(be32(png, 16) == 1800);
  CHECK(be32(png, 20) == 1800);
  CHECK(slurp(out / "report_gait.pdf").rfind("%PDF", 0) == 0);

  const fs::path old = fresh_dir("report_gait_old");
  const auto o = run_cli("report tests/data/report/run_erl tests/data/report/run_rl -o " + old.string());
  INFO(o.output);
  REQUIRE(o.code == 0);
  CHECK(o.output.find(std::string(report::kGaitNotMeasured) + "\n") != std::string::npos);
  CHECK(o.output.find("Torso height") == std::string::npos);
  CHECK(slurp(old / "report.md").find("Gait") == std::string::npos);
  for (const char* ext : {".svg", ".png", ".pdf"}) CHECK_FALSE(fs::exists(old / ("report_gait" + std::string(ext))));
  fs::remove_all(out);
  fs::remove_all(old);
}
