#include "report/csv_fields.h"

namespace erl2d::report {

std::vector<std::string> split_csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',') out.emplace_back();
    else if (c != '\r') out.back() += c;
  }
  return out;
}

}  // namespace erl2d::report
