// docs/experiments.md documents every column of every results file: under the file's bullet
// ("- `generations.csv`"), a table "| column | unit | meaning |" listing the columns in file
// order. A column added to a row's list without its docs row fails here.
#include <catch2/catch.hpp>

#include <sstream>
#include <vector>

#include "runfolder/controller_row.h"
#include "runfolder/csv_table.h"
#include "runfolder/episode_row.h"
#include "runfolder/failure_row.h"
#include "runfolder/generation_row.h"
#include "runfolder/timing_row.h"
#include "support/files.h"

namespace {

// The first cells of the table rows after the line starting with `bullet`, up to the table's end.
std::vector<std::string> documented_columns(const std::string& doc, const std::string& bullet) {
  std::istringstream in(doc.substr(doc.find(bullet) == std::string::npos ? doc.size() : doc.find(bullet)));
  std::vector<std::string> out;
  std::string line;
  bool in_table = false;
  while (std::getline(in, line)) {
    const std::size_t bar = line.find('|');
    if (bar == std::string::npos || line.find_first_not_of(' ') != bar) {
      if (in_table) break;
      continue;
    }
    in_table = true;
    std::string cell = line.substr(bar + 1, line.find('|', bar + 1) - bar - 1);
    cell.erase(0, cell.find_first_not_of(" `"));
    cell.erase(cell.find_last_not_of(" `") + 1);
    if (cell != "column" && cell.find("---") == std::string::npos) out.push_back(cell);
  }
  return out;
}

template <class Row>
std::vector<std::string> columns() {
  std::vector<std::string> out;
  Row r{};
  visit_columns(r, [&](const erl2d::runfolder::Column& c, const auto&) { out.emplace_back(c.name); });
  return out;
}

}  // namespace

TEST_CASE("docs/experiments.md documents every column of every results file, in file order",
          "[runfolder][docs]") {
  const std::string doc = erl2d::test::slurp(ERL2D_SOURCE_DIR "/docs/experiments.md");
  REQUIRE(!doc.empty());
  CHECK(documented_columns(doc, "- `generations.csv`") == columns<erl2d::runfolder::GenerationRow>());
  CHECK(documented_columns(doc, "- `episodes.csv`") == columns<erl2d::runfolder::EpisodeRow>());
  CHECK(documented_columns(doc, "- `failures.csv`") == columns<erl2d::runfolder::FailureRow>());
  CHECK(documented_columns(doc, "- `controllers.csv`") == columns<erl2d::runfolder::ControllerRow>());
  CHECK(documented_columns(doc, "- `timing.csv`") == columns<erl2d::runfolder::TimingRow>());
}
