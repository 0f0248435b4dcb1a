// The run's curves: every column but t as float32 (display precision), grouped into the charts
// a user reads a run by (whichever columns the CSV has, `eldyn simulate --out`'s names).
#include <algorithm>

#include "page_detail.hpp"

namespace eldyn::view::detail {
namespace {

// a chart: its title and the prefixes (joint columns) or names (scalars) it collects; a column
// of the second prefix is drawn dashed (a reference, an estimate)
struct Chart {
  const char* title;
  std::vector<std::string> prefixes, dashed_prefixes, names;
};

const std::vector<Chart> kCharts = {
    {"positions q (solid), references q_des (dashed), rad or m", {"q_"}, {"qdes_"}, {}},
    {"velocities qd", {"qd_"}, {}, {}},
    {"accelerations qdd", {"qdd_"}, {}, {}},
    {"torques tau", {"tau_"}, {}, {}},
    {"external torques tau_ext (solid), observer r (dashed)", {"tau_ext_"}, {"r_"}, {}},
    {"energies, J", {}, {}, {"kinetic_energy", "potential_energy", "energy", "work"}},
    {"Lyapunov function V", {}, {}, {"lyapunov"}},
    {"task position (x_d dashed), m", {}, {}, {"x", "y", "z", "x_d", "y_d", "z_d"}},
    {"task errors", {}, {}, {"position_error", "orientation_error"}},
};

// the joint a column `prefix + joint` names, its index in q, or -1
int joint_of(const std::vector<std::string>& joints, const std::string& column,
             const std::vector<std::string>& prefixes) {
  for (const std::string& p : prefixes)
    if (column.rfind(p, 0) == 0) {
      const auto it = std::find(joints.begin(), joints.end(), column.substr(p.size()));
      if (it != joints.end()) return static_cast<int>(it - joints.begin());
    }
  return -1;
}

// the entry of column c in a chart: which curve, which colour, dashed or not
Json entry(size_t c, int colour, bool dashed) {
  Json e;
  e["index"] = c, e["color"] = colour, e["dashed"] = dashed;
  return e;
}

// the chart of column c, its entry into `groups`; false when no chart takes it
bool place(Json& groups, const std::vector<std::string>& joints, const std::string& column,
           size_t c) {
  for (size_t g = 0; g < kCharts.size(); ++g) {
    const Chart& chart = kCharts[g];
    const int solid = joint_of(joints, column, chart.prefixes);
    const int dashed = joint_of(joints, column, chart.dashed_prefixes);
    const auto named = std::find(chart.names.begin(), chart.names.end(), column);
    const bool is_dashed = dashed >= 0 || (named != chart.names.end() && column.size() > 2 &&
                                           column.substr(column.size() - 2) == "_d");
    if (solid < 0 && dashed < 0 && named == chart.names.end()) continue;
    const int colour = solid >= 0    ? solid
                       : dashed >= 0 ? dashed
                                     : static_cast<int>((named - chart.names.begin()) % 3);
    groups[g]["columns"].push_back(entry(c, colour, is_dashed));
    return true;
  }
  return false;
}

}  // namespace

void add_curves(Json& j, const Model& model, const Run& run) {
  const std::vector<std::string> joints = model.joint_names();
  // the charts in their order, then one for the columns none of them takes
  Json groups = Json::array();
  for (const Chart& c : kCharts) groups.push_back({{"title", c.title}, {"columns", Json::array()}});
  groups.push_back({{"title", "other columns"}, {"columns", Json::array()}});
  Json curves = Json::array();
  for (size_t c = 0; c < run.columns.size(); ++c) {
    // each column as float32 in base64 (t too: the charts' x values are the exact t)
    std::vector<float> v(run.values[c].begin(), run.values[c].end());
    curves.push_back(static_cast<int>(c) == run.t ? ""
                                                  : base64(v.data(), v.size() * sizeof(float)));
    if (static_cast<int>(c) == run.t) continue;
    if (!place(groups, joints, run.columns[c], c))
      groups.back()["columns"].push_back(
          entry(c, static_cast<int>(groups.back()["columns"].size()), false));
  }
  // the charts that have curves
  Json used = Json::array();
  for (const Json& g : groups)
    if (!g["columns"].empty()) used.push_back(g);
  j["columns"] = run.columns, j["curves"] = curves, j["groups"] = used;
}

}  // namespace eldyn::view::detail
