// A report's timeseries.csv read back for the system tests: column name -> its cells, as printed.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace csb {

// Every column of the CSV at `path` by its header name; a row shorter than the header gives "?" in the missing
// cells, and a trailing comma an empty last cell.
inline std::map<std::string, std::vector<std::string>> ReadColumns(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  std::map<std::string, std::vector<std::string>> columns;
  for (size_t r = 1; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[0].size(); ++c) columns[rows[0][c]].push_back(c < rows[r].size() ? rows[r][c] : "?");
  return columns;
}

}  // namespace csb
