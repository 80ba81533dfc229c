#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "report/curve_svg.h"
#include "report/markdown_table.h"
#include "report/nice_ticks.h"
#include "report/report_markdown.h"
#include "report_fixtures.h"
#include "support/run_cli.h"
#include "support/files.h"

using erl2d::test::report_data;
using erl2d::test::run_cli;
using erl2d::test::summarize;
namespace report = erl2d::report;
namespace fs = std::filesystem;
using Catch::Detail::Approx;

namespace {
using erl2d::test::slurp;
fs::path temp_dir(const std::string& name) { return erl2d::test::fresh_dir("report_" + name); }
const char* const kTable =
    "| Method | Trials | Generations | Fitness (final x, m) | Last-episode return |\n"
    "|---|---:|---:|---:|---:|\n"
    "| erl | 2 | 3 | 4.500 ± 0.707 | 37.500 ± 3.536 |\n"
    "| rl-only | 2 | 3 | 0.750 ± 0.354 | 3.000 ± 1.414 |\n";
}  // namespace

TEST_CASE("Table 2.1 of the fixture, exactly", "[report]") {
  const report::Summary s = summarize({report_data("run_rl"), report_data("run_erl")});
  CHECK(report::final_table_markdown(s) == kTable);
  CHECK(report::curve_table_markdown(s.methods[1]) ==
        "| Generation | Trials | Fitness (final x, m) | Last-episode return |\n"
        "|---:|---:|---:|---:|\n"
        "| 0 | 2 | -0.500 ± 0.000 | -2.500 ± 0.707 |\n"
        "| 1 | 2 | -0.100 ± 0.141 | -0.500 ± 0.707 |\n"
        "| 2 | 2 | 0.750 ± 0.354 | 3.000 ± 1.414 |\n");
  const report::Summary u = summarize({report_data("uneven")});
  CHECK(report::final_table_markdown(u).find("| erl | 2 | 2 (of up to 3) | 3.000 ± 1.414 | 28.000 ± 16.971 |\n") !=
        std::string::npos);
}

TEST_CASE("the report document holds the table, what it means, and the figures", "[report]") {
  const report::Summary s = summarize({report_data("uneven")});
  report::ReportSources src{{"runs/a"}, 2, "report_return.svg", "report_fitness.svg", "", "", "", ""};
  const std::string md = report::report_markdown(s, src);
  CHECK(md.rfind("# ERL vs RL only", 0) == 0);
  CHECK(md.find("Read from `runs/a` (2 trials).") != std::string::npos);
  CHECK(md.find(report::final_table_markdown(s)) != std::string::npos);
  CHECK(md.find("highest fitness") != std::string::npos);
  CHECK(md.find("sample standard deviation") != std::string::npos);
  CHECK(md.find("- erl: trials differ in length") != std::string::npos);
  CHECK(md.find("](report_return.svg)") != std::string::npos);
  CHECK(md.find("### erl (2 trials)") != std::string::npos);
}

TEST_CASE("the figures are SVG with both methods, and the same every time", "[report]") {
  const report::Summary s = summarize({report_data("run_erl"), report_data("run_rl")});
  for (const auto q : {report::Quantity::kLastReturn, report::Quantity::kFitness}) {
    const std::string svg = report::curve_svg(s, q);
    CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(svg.size() > 7);
    CHECK(svg.substr(svg.size() - 7) == "</svg>\n");
    CHECK(svg.find(">erl (2)</text>") != std::string::npos);
    CHECK(svg.find(">rl-only (2)</text>") != std::string::npos);
    CHECK(svg.find("stroke-dasharray") != std::string::npos);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg == report::curve_svg(s, q));
  }
  CHECK(report::curve_svg(s, report::Quantity::kLastReturn).find("last-episode return") != std::string::npos);
  CHECK(report::curve_svg(s, report::Quantity::kFitness).find("final torso x (m)") != std::string::npos);
  // A NaN point (everyone failed) breaks the line and writes no "nan" coordinate.
  CHECK(report::curve_svg(summarize({report_data("all_nan")}), report::Quantity::kFitness).find("nan") ==
        std::string::npos);
}

TEST_CASE("erl2d report writes report.md and both figures and prints the table", "[report][cli]") {
  const fs::path out = temp_dir("cli");
  const auto r = run_cli("report tests/data/report/run_erl tests/data/report/run_rl -o " + out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.rfind(kTable, 0) == 0);
  CHECK(r.output.find("wrote ") != std::string::npos);
  const std::string md = slurp(out / "report.md");
  CHECK(md.find(kTable) != std::string::npos);
  CHECK(md.find("Read from `tests/data/report/run_erl`, `tests/data/report/run_rl` (4 trials).") !=
        std::string::npos);
  for (const char* f : {"report_return.svg", "report_fitness.svg"}) {
    const std::string svg = slurp(out / f);
    CHECK(svg.rfind("<svg", 0) == 0);
    CHECK(svg.find("rl-only") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(out / "report.md.tmp"));
  // Twice: the same bytes.
  const std::string first = slurp(out / "report_return.svg");
  REQUIRE(run_cli("report tests/data/report/run_erl tests/data/report/run_rl -o " + out.string()).code == 0);
  CHECK(slurp(out / "report_return.svg") == first);
  fs::remove_all(out);
}

TEST_CASE("erl2d report writes into the first folder by default", "[report][cli]") {
  const fs::path tmp = temp_dir("default_out");
  fs::copy(report_data("run_erl"), tmp / "run", fs::copy_options::recursive);
  const auto r = run_cli("report " + (tmp / "run").string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(fs::exists(tmp / "run" / "report.md"));
  CHECK(fs::exists(tmp / "run" / "report_return.svg"));
  CHECK(fs::exists(tmp / "run" / "report_fitness.svg"));
  fs::remove_all(tmp);
}

TEST_CASE("erl2d report on a broken trial exits 2 naming the file and line", "[report][cli]") {
  const fs::path out = temp_dir("broken");
  const auto r = run_cli("report tests/data/report/run_erl tests/data/report/bad_number -o " + out.string());
  INFO(r.output);
  CHECK(r.code == 2);
  CHECK(r.output.find("tests/data/report/bad_number/generations.csv:3: column fitness") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "report.md"));
  const auto missing = run_cli("report tests/data/report/no_such_run");
  CHECK(missing.code == 2);
  CHECK(missing.output.find("tests/data/report/no_such_run: no such folder") != std::string::npos);
  CHECK(run_cli("report").code == 2);
  const auto help = run_cli("report --help");
  CHECK(help.code == 0);
  CHECK(help.output.find("Usage") != std::string::npos);
  fs::remove_all(out);
}

TEST_CASE("axis ticks fall on 1, 2 or 5 times a power of ten", "[report]") {
  const report::Ticks x = report::nice_ticks(0, 49, 8, 1, false);
  CHECK(x.step == 10);
  CHECK(x.values == std::vector<double>{0, 10, 20, 30, 40});
  CHECK(x.decimals == 0);
  CHECK(x.hi == 49);
  const report::Ticks y = report::nice_ticks(-0.45, 1.1, 6, 0, true);
  CHECK(y.step == Approx(0.5));
  CHECK(y.decimals == 1);
  CHECK(y.lo == Approx(-0.5));
  CHECK(y.hi == Approx(1.5));
  REQUIRE(y.values.size() == 5);
  CHECK_FALSE(std::signbit(y.values[1]));  // 0 prints as "0.0", never "-0.0"
  const report::Ticks one = report::nice_ticks(-21089.8, -21089.8, 6, 0, true);  // one value: room around it
  CHECK(one.lo < -21089.8);
  CHECK(one.hi > -21089.8);
  CHECK(one.values.size() >= 3);
}

TEST_CASE("erl2d report --label compares two variants of one method, and labels them itself when unlabelled",
          "[report][cli][labels]") {
  const fs::path out = temp_dir("labels");
  // The same erl trials twice, as two variants: the groups are the labels.
  const auto r = run_cli("report --label base=tests/data/report/run_erl --label mine=tests/data/report/run_erl -o " +
                         out.string());
  INFO(r.output);
  REQUIRE(r.code == 0);
  const char* const table =
      "| Label | Method | Trials | Generations | Fitness (final x, m) | Last-episode return |\n"
      "|---|---|---:|---:|---:|---:|\n"
      "| base | erl | 2 | 3 | 4.500 ± 0.707 | 37.500 ± 3.536 |\n"
      "| mine | erl | 2 | 3 | 4.500 ± 0.707 | 37.500 ± 3.536 |\n";
  CHECK(r.output.rfind(table, 0) == 0);
  CHECK(r.output.find("| base vs mine (n = 2, 2) | Fitness (final x, m) |") != std::string::npos);
  CHECK(slurp(out / "report.md").find("`tests/data/report/run_erl (label mine)`") != std::string::npos);
  // Unlabelled, one method from two folders: each folder's own name (no run.json names a config).
  const fs::path tmp = temp_dir("labels_default");
  fs::copy(report_data("run_erl"), tmp / "baseline", fs::copy_options::recursive);
  fs::copy(report_data("run_erl"), tmp / "variant", fs::copy_options::recursive);
  const auto d = run_cli("report " + (tmp / "baseline").string() + " " + (tmp / "variant").string() + " " +
                         "tests/data/report/run_rl -o " + out.string());
  INFO(d.output);
  REQUIRE(d.code == 0);
  CHECK(d.output.find("| baseline | erl | 2 |") != std::string::npos);
  CHECK(d.output.find("| variant | erl | 2 |") != std::string::npos);
  CHECK(d.output.find("| rl-only | rl-only | 2 |") != std::string::npos);
  // A label that mixes methods, and a bad --label, are refused.
  const auto mixed = run_cli("report --label x=tests/data/report/run_erl --label x=tests/data/report/run_rl -o " +
                             out.string());
  CHECK(mixed.code == 2);
  CHECK(mixed.output.find("label x holds trials of two methods") != std::string::npos);
  const auto bad = run_cli("report --label =tests/data/report/run_erl");
  CHECK(bad.code == 2);
  CHECK(bad.output.find("--label =tests/data/report/run_erl: expected NAME=DIR") != std::string::npos);
  fs::remove_all(out);
  fs::remove_all(tmp);
}

TEST_CASE("erl2d report writes the curves and the table as tidy CSV with exact numbers", "[report][cli][csv]") {
  const fs::path out = temp_dir("csv");
  REQUIRE(run_cli("report tests/data/report/run_erl tests/data/report/run_rl -o " + out.string()).code == 0);
  const std::string curves = slurp(out / "report_curves.csv");
  CHECK(curves.rfind("label,generation,quantity,mean,std,n,min,max\n", 0) == 0);
  // 2 methods x 3 generations x 2 quantities, and the header.
  CHECK(std::count(curves.begin(), curves.end(), '\n') == 13);
  CHECK(curves.find("\nerl,2,fitness,4.5,0.7071067811865476,2,4,5\n") != std::string::npos);
  const std::string table = slurp(out / "report_table.csv");
  CHECK(table ==
        "label,method,trials,generations,quantity,mean,std,n,min,max\n"
        "erl,erl,2,3,fitness,4.5,0.7071067811865476,2,4,5\n"
        "erl,erl,2,3,last_return,37.5,3.5355339059327378,2,35,40\n"
        "rl-only,rl-only,2,3,fitness,0.75,0.3535533905932738,2,0.5,1\n"
        "rl-only,rl-only,2,3,last_return,3,1.4142135623730951,2,2,4\n");
  fs::remove_all(out);
}
