// The figure of `eldyn simulate --plot` (simulate.hpp): a gnuplot script that reads the run's
// CSV, run as `gnuplot SCRIPT` (posix_spawnp, no shell: no path is ever parsed by one).
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common.hpp"
#include "gnuplot.hpp"
#include "simulate.hpp"

extern char** environ;

namespace eldyn::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kInstallHint = "--plot needs gnuplot (apt-get install gnuplot-nox)";

std::string quoted(const std::string& s) {
  return gnuplot_quoted(s);
}

// gnuplot's expression for the value of CSV column c (0-based)
std::string col(int c) {
  return "column(" + std::to_string(c + 1) + ")";
}

// one curve of the data file: "data skip 1 using 1:(expr) with lines ..."
std::string curve(const std::string& expr, const std::string& style, const std::string& title) {
  return "data skip 1 using 1:(" + expr + ") with lines " + style +
         (title.empty() ? " notitle" : " title " + quoted(title));
}

// "plot a, \\\n  b, ..."
std::string plot(const std::vector<std::string>& curves) {
  std::string s = "plot ";
  for (size_t i = 0; i < curves.size(); ++i) s += (i ? ", \\\n     " : "") + curves[i];
  return s + "\n";
}

// the panel's position on the canvas (fractions of its width and height) and its labels
std::string panel(double x, double y, double w, double h, const std::string& title,
                  const std::string& ylabel) {
  std::ostringstream s;
  s << "set origin " << x << "," << y << "\nset size " << w << "," << h << "\nset title "
    << quoted(title) << "\nset ylabel " << quoted(ylabel) << "\n";
  return s.str();
}

// x with 17 significant digits, as gnuplot reads it back exactly
std::string exact(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// the rows of the canvas: two of 2 panels of height h1 under the figure's title, then V and
// the task and observer row, each of height h3 across the whole width
struct Layout {
  int full = 0;  ///< the full-width rows: V, the task and the observer
  double top = 0.95, h1 = 0, h3 = 0;
  explicit Layout(const CsvColumns& c)
      : full(int(c.lyapunov) + int(c.task || c.observer)),
        h1(full == 0   ? 0.5 * top
           : full == 1 ? 0.36 * top
                       : 0.28 * top),
        h3(full ? (top - 2 * h1) / full : 0) {}
  /// the canvas' height in pixels
  int height() const { return 900 + 300 * full; }
};

// the terminal, the output, the data file and what every panel shares
std::string preamble(const Figure& f) {
  std::ostringstream s;
  s << "set terminal pngcairo size 1200," << Layout(f.columns).height()
    << " noenhanced font 'sans,10' linewidth 1.2\n"
    << "set output " << quoted(f.png) << "\n"
    << "data = " << quoted(f.csv) << "\n"
    << "set datafile separator ','\n"
    << "set grid\nset key outside top center horizontal Left reverse samplen 2 width -2 maxrows 2 "
       "font ',9'\nset xlabel 't (s)'\n"
    << "set lmargin 12\nset multiplot title " << quoted(f.title) << " font ',12'\n";
  return s.str();
}

// the top row: q and q_des; the tracking error q - q_des, or the velocities without a reference
std::string motion_panels(const Figure& f, const Layout& l) {
  const CsvColumns& c = f.columns;
  const std::string pos = f.prismatic ? "rad or m" : "rad";
  // 1: q (solid) and q_des (dashed), one colour per joint
  std::vector<std::string> curves;
  for (int j = 0; j < c.n; ++j)
    curves.push_back(curve(col(c.q(j)), "lc " + std::to_string(j + 1) + " dt 1",
                           f.joints[static_cast<size_t>(j)]));
  if (f.reference)
    for (int j = 0; j < c.n; ++j)
      curves.push_back(curve(col(c.qdes(j)), "lc " + std::to_string(j + 1) + " dt 2", ""));
  const char* title = f.task        ? "joint positions: q (solid), the posture q_0 (dashed)"
                      : f.reference ? "joint positions: q (solid), q_des (dashed)"
                                    : "joint positions q";
  std::string s = panel(0, l.top - l.h1, 0.5, l.h1, title, "q (" + pos + ")") + plot(curves);
  // 2: the tracking error q - q_des, or the velocities when there is no reference
  curves.clear();
  for (int j = 0; j < c.n; ++j)
    curves.push_back(curve(f.reference ? col(c.q(j)) + " - " + col(c.qdes(j)) : col(c.qd(j)),
                           "lc " + std::to_string(j + 1), f.joints[static_cast<size_t>(j)]));
  return s +
         panel(0.5, l.top - l.h1, 0.5, l.h1,
               f.task        ? "posture deviation q - q_0 (in the task's null space)"
               : f.reference ? "tracking error q - q_des"
                             : "joint velocities qd (no reference)",
               f.reference ? "q - q_des (" + pos + ")" : "qd (" + pos + "/s)") +
         plot(curves);
}

// the second row: the torques (or for an unactuated arm the energy balance E - E(0) - W), and
// the energies from their values at t = 0
std::string effort_panels(const Figure& f, const Layout& l) {
  const CsvColumns& c = f.columns;
  const std::string e0 = exact(f.energy0), p0 = exact(f.potential0);
  // 3: the torques, or the energy balance error
  std::vector<std::string> curves;
  std::string s;
  if (f.actuated) {
    for (int j = 0; j < c.n; ++j)
      curves.push_back(
          curve(col(c.tau(j)), "lc " + std::to_string(j + 1), f.joints[static_cast<size_t>(j)]));
    s = panel(0, l.top - 2 * l.h1, 0.5, l.h1, "applied torques tau (after saturation)",
              std::string("tau (") + (f.prismatic ? "N m or N" : "N m") + ")");
  } else {
    curves.push_back(
        curve(col(c.energy()) + " - (" + e0 + ") - " + col(c.work()), "lc 7", "E - E(0) - W"));
    s = panel(0, l.top - 2 * l.h1, 0.5, l.h1,
              "energy balance error E(t) - E(0) - W(t) (no controller)", "E - E(0) - W (J)");
  }
  s += plot(curves);
  // 4: the energies from their values at t = 0 (P's zero is arbitrary), and the work W, which
  // E - E(0) follows (the power balance)
  curves = {curve(col(c.kinetic()), "lc rgb '#1f77b4'", "K"),
            curve(col(c.potential()) + " - (" + p0 + ")", "lc rgb '#2ca02c'", "P - P(0)"),
            curve(col(c.energy()) + " - (" + e0 + ")", "lc rgb '#000000' lw 1.5", "E - E(0)"),
            curve(col(c.work()), "lc rgb '#d62728' dt 2", "W")};
  return s +
         panel(0.5, l.top - 2 * l.h1, 0.5, l.h1,
               "energy from t = 0: E(0) = " + fmt(f.energy0, 6) +
                   " J, P(0) = " + fmt(f.potential0, 6) + " J",
               "energy (J)") +
         plot(curves);
}

// the bottom row: the task's errors and the observer's r against the true J^T F, side by side
// when both are there
std::string interaction_panels(const Figure& f, const Layout& l) {
  const CsvColumns& c = f.columns;
  const double w = c.task && c.observer ? 0.5 : 1;
  std::string s;
  if (c.task)
    s += panel(0, 0, w, l.h3, "task error: |p_d - p| (m, left), |log(R_d R^T)| (rad, right)",
               "|p_d - p| (m)") +
         "set y2tics\nset y2label 'rad'\n" +
         plot({curve(col(c.task_column(6)), "lc rgb '#1f77b4'", "|p_d - p|"),
               "data skip 1 using 1:(" + col(c.task_column(7)) +
                   ") axes x1y2 with lines lc rgb '#d62728' title 'orientation'"}) +
         "unset y2tics\nunset y2label\n";
  if (!c.observer) return s;
  std::vector<std::string> curves;
  for (int j = 0; j < c.n; ++j) {
    const std::string colour = "lc " + std::to_string(j + 1);
    curves.push_back(curve(col(c.r(j)), colour + " dt 1", f.joints[static_cast<size_t>(j)]));
    curves.push_back(curve(col(c.tau_ext(j)), colour + " dt 2", ""));
  }
  return s +
         panel(1 - w, 0, w, l.h3, "momentum observer: r (solid), the true J^T F (dashed)",
               std::string("r (") + (f.prismatic ? "N m or N" : "N m") + ")") +
         plot(curves);
}

// the whole script
std::string script(const Figure& f) {
  const Layout l(f.columns);
  std::string s = preamble(f) + motion_panels(f, l) + effort_panels(f, l);
  if (f.columns.task || f.columns.observer) s += interaction_panels(f, l);
  // 5: the controller's Lyapunov function, above the interaction row when there is one
  const double y = f.columns.task || f.columns.observer ? l.h3 : 0;
  if (f.columns.lyapunov)
    s += panel(0, y, 1, l.h3, "Lyapunov function V of the closed loop (docs/simulate.md)",
               std::string("V (J)") + (f.lyapunov_log ? ", log scale" : "")) +
         (f.lyapunov_log ? "set logscale y\nset format y '%.0e'\n" : "") +
         plot({curve(col(f.columns.lyapunov_column()), "lc rgb '#9467bd' lw 1.5", "V")});
  return s + "unset multiplot\nset output\n";
}

// the last non-empty line of a file ("" when none)
std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r^") != std::string::npos) last = line;
  return last;
}

}  // namespace

std::vector<std::string> CsvColumns::header(const std::vector<std::string>& joints) const {
  std::vector<std::string> h{"t"};
  for (const char* prefix : {"q_", "qd_", "qdes_", "tau_"})
    for (const std::string& j : joints) h.push_back(prefix + j);
  for (const char* name : {"kinetic_energy", "potential_energy", "energy"}) h.emplace_back(name);
  if (lyapunov) h.emplace_back("lyapunov");
  h.emplace_back("work");
  if (task)
    for (const char* name :
         {"x", "y", "z", "x_d", "y_d", "z_d", "position_error", "orientation_error"})
      h.emplace_back(name);
  if (external)
    for (const std::string& j : joints) h.push_back("tau_ext_" + j);
  if (observer) {
    for (const std::string& j : joints) h.push_back("r_" + j);
    h.emplace_back("collision");
  }
  return h;
}

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "eldyn-simulate-XXXXXX").string();
  if (!mkdtemp(pattern.data()))
    throw std::runtime_error("cannot make a temporary directory in " +
                             fs::temp_directory_path().string() + ": " + std::strerror(errno));
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void require_gnuplot() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string exe = (dir.empty() ? "." : dir) + "/gnuplot";
    struct stat st {};
    if (stat(exe.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(exe.c_str(), X_OK) == 0)
      return;
  }
  throw std::invalid_argument(std::string(kInstallHint) + ": no gnuplot on PATH");
}

std::string gnuplot_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "''";
    else
      q += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
  }
  return q + "'";
}

void run_gnuplot(const std::string& script_text, const std::string& png) {
  const TempDir tmp;
  std::error_code ec;
  fs::remove(png, ec);  // an old image is not taken for a new one
  const std::string gp = tmp.file("plot.gp"), err = tmp.file("gnuplot.err");
  std::ofstream(gp) << script_text;
  // gnuplot SCRIPT, stdin and stdout /dev/null, stderr kept for the message
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::string name = "gnuplot";
  std::vector<char*> argv{name.data(), const_cast<char*>(gp.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw std::invalid_argument(std::string(kInstallHint) +
                                ": cannot run gnuplot: " + std::strerror(rc));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string why = last_line(err);
    throw std::invalid_argument(std::string(kInstallHint) + ": gnuplot failed" +
                                (why.empty() ? "" : ": " + why));
  }
  if (fs::file_size(png, ec) == 0 || ec)
    throw std::invalid_argument("--plot " + png + ": gnuplot wrote no image");
}

void draw(const Figure& f) {
  run_gnuplot(script(f), f.png);
}

}  // namespace eldyn::cli
