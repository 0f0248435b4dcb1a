// A run CSV (as `eldyn simulate --out` or `eldyn excite` write it, or any CSV with `t` and
// `q_<joint>` columns) read and checked against the model; every problem is one line naming
// the file.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "view.hpp"

namespace eldyn::view {
namespace {

// the comma-separated fields of a line (no quoting: the tool's CSVs have none)
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// one finite number, the whole field; else an error naming the line and the column
double number(const Run& run, const std::string& text, int line, size_t column) {
  double x = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, x);
  if (ec != std::errc() || p != end || !std::isfinite(x))
    throw std::invalid_argument(run.path + ": line " + std::to_string(line) + ", column " +
                                run.columns[column] + ": '" + text + "' is not a finite number");
  return x;
}

// the column of `name`, -1 when absent
int column(const Run& run, const std::string& name) {
  for (size_t i = 0; i < run.columns.size(); ++i)
    if (run.columns[i] == name) return static_cast<int>(i);
  return -1;
}

// the columns the page needs: t and q_<joint> for each coordinate, and no q_ of another joint
void check_columns(Run& run, const Model& model) {
  const std::vector<std::string> joints = model.joint_names();
  std::string list;
  for (const std::string& j : joints) list += (list.empty() ? "" : ", ") + j;
  if ((run.t = column(run, "t")) < 0)
    throw std::invalid_argument(run.path + ": no column t (the time, s)");
  for (const std::string& j : joints) {
    run.q.push_back(column(run, "q_" + j));
    if (run.q.back() < 0)
      throw std::invalid_argument(run.path + ": no column q_" + j + " (the model " +
                                  model.source() + " has the joints " + list + ")");
  }
  for (const std::string& c : run.columns)
    if (c.rfind("q_", 0) == 0 &&
        std::find(joints.begin(), joints.end(), c.substr(2)) == joints.end())
      throw std::invalid_argument(run.path + ": column " + c + " names no joint of the model " +
                                  model.source() + " (its joints: " + list + ")");
}

// the rows after the header, column by column; t increasing
void read_rows(Run& run, std::istream& in) {
  run.values.assign(run.columns.size(), {});
  int line = 1;
  for (std::string text; std::getline(in, text);) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    const std::vector<std::string> f = fields(text);
    if (f.size() != run.columns.size())
      throw std::invalid_argument(run.path + ": line " + std::to_string(line) + ": " +
                                  std::to_string(f.size()) + " values, the header has " +
                                  std::to_string(run.columns.size()));
    for (size_t c = 0; c < f.size(); ++c) run.values[c].push_back(number(run, f[c], line, c));
    const auto& t = run.values[static_cast<size_t>(run.t)];
    if (t.size() > 1 && t.back() <= t[t.size() - 2])
      throw std::invalid_argument(run.path + ": line " + std::to_string(line) +
                                  ": t does not increase");
  }
  if (run.values[static_cast<size_t>(run.t)].empty())
    throw std::invalid_argument(run.path + ": no samples (a header only)");
}

}  // namespace

Run read_run(const std::string& path, const Model& model) {
  Run run;
  run.path = path;
  std::ifstream in(path, std::ios::binary);
  std::string header;
  if (!in || !std::getline(in, header))
    throw std::invalid_argument(path + ": cannot be read (no such file, or empty)");
  if (!header.empty() && header.back() == '\r') header.pop_back();
  run.columns = fields(header);
  check_columns(run, model);
  read_rows(run, in);
  return run;
}

}  // namespace eldyn::view
