// `eldyn simulate`: the columns of its CSV (simulate.cpp writes it) and the figure gnuplot draws
// from it (plot.cpp).
#pragma once

#include <string>
#include <vector>

namespace eldyn::cli {

/// The CSV's columns, 0-based: t, then q_<joint> for every joint, then qd_, qdes_, tau_, then
/// kinetic_energy, potential_energy, energy, lyapunov (only for a controller that has one), work.
struct CsvColumns {
  int n = 0;              ///< joints
  bool lyapunov = false;  ///< the lyapunov column is there

  int t() const { return 0; }
  int q(int j) const { return 1 + j; }
  int qd(int j) const { return 1 + n + j; }
  int qdes(int j) const { return 1 + 2 * n + j; }
  int tau(int j) const { return 1 + 3 * n + j; }
  int kinetic() const { return 1 + 4 * n; }
  int potential() const { return 2 + 4 * n; }
  int energy() const { return 3 + 4 * n; }
  int lyapunov_column() const { return 4 + 4 * n; }  ///< only when `lyapunov`
  int work() const { return lyapunov ? 5 + 4 * n : 4 + 4 * n; }
  int count() const { return work() + 1; }

  /// The header row's names, in column order.
  std::vector<std::string> header(const std::vector<std::string>& joints) const;
};

/// What the figure shows and where it goes.
struct Figure {
  std::string csv;                  ///< the CSV to read (CsvColumns), at most a few thousand rows
  std::string png;                  ///< the PNG to write
  std::string title;                ///< the figure's title
  std::vector<std::string> joints;  ///< joint names, in q order
  CsvColumns columns;
  bool prismatic = false;     ///< some joint is prismatic: positions in rad or m
  bool reference = true;      ///< a trajectory: q_des and q - q_des (else q_des = q: qd instead)
  bool actuated = true;       ///< a controller: torques (else E - E(0) - W instead)
  bool lyapunov_log = false;  ///< V on a logarithmic axis
  double energy0 = 0;         ///< E(0), J
  double potential0 = 0;      ///< P(0), J
  long rows = 0;              ///< data rows of the CSV
};

/// A fresh private directory under the system's temporary directory, removed with its contents
/// when this goes out of scope: the CSV of a --plot without --out, the gnuplot script.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// dir/name
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

/// Throws std::invalid_argument "--plot needs gnuplot (apt-get install gnuplot-nox): ..." when
/// no gnuplot is on PATH.
void require_gnuplot();

/// Draws the figure with gnuplot (pngcairo): a 2 x 2 multiplot of positions, tracking error,
/// torques and energies, and a full-width panel of V under it when the CSV has one. Throws
/// std::invalid_argument naming --plot when gnuplot fails or writes no image.
void draw(const Figure& figure);

}  // namespace eldyn::cli
