#pragma once
// A whole generation on one page: every individual's body at rest in a grid, one common scale,
// each with its caption (erl2d render RUN_DIR --generation G).
#include <span>
#include <string>
#include <vector>

#include "sim/model.h"

namespace erl2d::viz {

struct SheetCell {
  const sim::Model* model = nullptr;  // the body (compiled); not owned
  std::vector<std::string> lines;     // caption lines under the body, first in bold
  bool highlight = false;             // framed in colour (the generation's best)
};

// `title` above the grid; `columns` cells per row (>= 1).
std::string render_contact_sheet(std::span<const SheetCell> cells, const std::string& title, int columns);

}  // namespace erl2d::viz
