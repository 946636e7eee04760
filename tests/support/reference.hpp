#pragma once
// Reading the published reference tables of tests/golden/data (CSV with a header; provenance in its README.md).

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipman::test {

using Row = std::map<std::string, std::string>;

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else if (c != '\r') cell += c;
  }
  cells.push_back(cell);
  return cells;
}

/// Rows of `name` in the reference directory, keyed by column name.
inline std::vector<Row> reference_table(const std::string& name) {
  const std::string path = std::string(SHIPMAN_REFERENCE_DIR) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference table " + path);
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split_csv_line(line);
    Row row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = i < cells.size() ? cells[i] : "";
    rows.push_back(row);
  }
  return rows;
}

inline double num(const Row& row, const std::string& column) { return std::stod(row.at(column)); }

inline std::string mariner_path() { return std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner.toml"; }

}  // namespace shipman::test
