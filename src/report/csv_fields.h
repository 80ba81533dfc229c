#pragma once
// One line of the CSV files erl2d writes (generations.csv, episodes.csv, goldens): its fields
// split at commas, a trailing '\r' dropped. erl2d's CSVs quote no field but failures.csv's reason.
#include <string>
#include <vector>

namespace erl2d::report {

std::vector<std::string> split_csv_fields(const std::string& line);

}  // namespace erl2d::report
