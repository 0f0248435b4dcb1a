// A CSV that `eldyn simulate --out` wrote, read back by the CLI tests: the header's names and the
// rows of numbers (no quoting: the bundled models' joint names have no commas).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace eldyn::testing {

/// A CSV read back: the header and the rows of numbers.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// the index of column `name`; fails the test when there is none
  size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<size_t>(it - header.begin());
  }
};

inline Csv read_csv(const std::string& path) {
  Csv csv;
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::stringstream h(line);
  for (std::string name; std::getline(h, name, ',');) csv.header.push_back(name);
  while (std::getline(f, line)) {
    std::vector<double> row;
    std::stringstream r(line);
    for (std::string x; std::getline(r, x, ',');) row.push_back(std::strtod(x.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace eldyn::testing
