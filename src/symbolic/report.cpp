// The derivation report of `eldyn derive` (docs/derive.md): the lecture's steps for one robot,
// in Markdown with LaTeX math or as a LaTeX document (the expressions printed by printer.hpp).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <eldyn/eldyn.hpp>
#include <eldyn/identities.hpp>
#include <eldyn/symbolic/report.hpp>
#include <random>
#include <sstream>

#include "printer.hpp"

namespace eldyn::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// --- the document ---

// The document in one of the two formats: headings, paragraphs, displayed math, lists.
class Writer {
 public:
  explicit Writer(ReportFormat f) : f_(f) {}
  bool latex() const { return f_ == ReportFormat::latex; }
  void heading(int level, const std::string& text) {
    if (latex())
      os_ << (level == 1 ? "\\section*{" : "\\subsection*{") << text << "}\n\n";
    else
      os_ << std::string(static_cast<size_t>(level), '#') << " " << text << "\n\n";
  }
  void para(const std::string& text) { os_ << text << "\n\n"; }
  // $$ ... $$ (Markdown, rendered by GitHub) or \[ ... \]
  void display(const std::string& math) {
    if (latex())
      os_ << "\\[\n" << math << "\n\\]\n\n";
    else
      os_ << "$$\n" << math << "\n$$\n\n";
  }
  // a bulleted list
  void items(const std::vector<std::string>& list) {
    if (list.empty()) return;
    if (latex()) os_ << "\\begin{itemize}\n";
    for (const std::string& i : list) os_ << (latex() ? "\\item " : "- ") << i << "\n";
    if (latex()) os_ << "\\end{itemize}\n";
    os_ << "\n";
  }
  // s as code: `s`, or \texttt{s} with TeX's special characters escaped
  std::string code(const std::string& s) const {
    if (!latex()) return "`" + s + "`";
    std::string e;
    for (char c : s)
      e += (c == '_' || c == '#' || c == '%' || c == '&') ? std::string("\\") + c
                                                          : std::string(1, c);
    return "\\texttt{" + e + "}";
  }
  std::string str() const { return os_.str(); }

 private:
  ReportFormat f_;
  std::ostringstream os_;
};

// a 0-based index as the 1-based one of the symbols' names
std::string idx(int i) {
  return std::to_string(i + 1);
}

// i, j, k as a subscript: "12" (n < 10), "1,2" otherwise
std::string sub(const Derivation& d, std::initializer_list<int> is) {
  std::string s;
  // appended piece by piece: g++ 12 warns falsely (-Wrestrict, GCC bug 105651) on
  // "literal" + std::string
  for (int i : is) {
    if (!s.empty() && d.n >= 10) s += ',';
    s += idx(i);
  }
  return s;
}

// The report: one method per section of the lecture's derivation, in its order.
class Report {
 public:
  Report(const Model& model, const Derivation& d, const ReportOptions& o)
      : model_(model), d_(d), o_(o), print_(d), w_(o.format) {}

  std::string run() {
    preamble();
    coordinates();
    frames();
    jacobians();
    mass_matrix();
    gravity();
    lagrangian();
    christoffel();
    coriolis();
    equations();
    skew();
    // the entries left out, and the LaTeX document around the text
    if (omitted_ > 0)
      w_.para(std::to_string(omitted_) + " entries have more than " + std::to_string(o_.max_terms) +
              " terms and are not printed; " + w_.code(o_.full_command) + " prints every entry.");
    std::string s = w_.str();
    if (w_.latex())
      s = "\\documentclass[10pt]{article}\n\\usepackage[margin=2cm]{geometry}\n"
          "\\usepackage{amsmath,amssymb}\n\\allowdisplaybreaks\n\\begin{document}\n" +
          s + "\\end{document}\n";
    return s;
  }

 private:
  // printed at all: at most max_terms terms (0: no limit)
  bool fits(const ex& e) const { return o_.max_terms == 0 || Derivation::size(e) <= o_.max_terms; }

  // an entry's right-hand side: its pretty form, or its size when too long
  std::vector<std::string> rhs(const ex& e) {
    if (!fits(e)) {
      ++omitted_;
      return {"\\text{(" + std::to_string(Derivation::size(e)) + " terms, not printed)}"};
    }
    return print_.terms(d_.pretty(e));
  }

  // the right-hand side on one line
  std::string inline_rhs(const ex& e) {
    std::string s;
    for (const std::string& t : rhs(e)) s += (s.empty() ? "" : " ") + t;
    return s;
  }

  // "lhs &= t1 t2 t3 t4 \\ &\quad t5 ..." lines of an aligned block
  std::string equation(const std::string& lhs, const ex& e) {
    const std::vector<std::string> ts = rhs(e);
    std::string s = lhs + " &= ";
    for (size_t i = 0; i < ts.size(); ++i) {
      if (i > 0 && i % 4 == 0) s += " \\\\\n  &\\quad ";
      s += (i % 4 == 0 ? "" : " ") + ts[i];
    }
    return s;
  }

  // an aligned display of `lhs &= rhs` lines
  void block(const std::vector<std::pair<std::string, ex>>& entries) {
    if (entries.empty()) return;
    std::string s = "\\begin{aligned}\n";
    for (size_t i = 0; i < entries.size(); ++i)
      s += "  " + equation(entries[i].first, entries[i].second) +
           (i + 1 < entries.size() ? " \\\\\n" : "\n");
    w_.display(s + "\\end{aligned}");
  }

  // a 3-vector or a 3 x m matrix of entries
  std::string pmatrix(const std::vector<std::vector<ex>>& rows) {
    std::string s = "\\begin{pmatrix}";
    for (size_t r = 0; r < rows.size(); ++r) {
      for (size_t c = 0; c < rows[r].size(); ++c) s += (c ? " & " : " ") + inline_rhs(rows[r][c]);
      s += r + 1 < rows.size() ? " \\\\" : " ";
    }
    return s + "\\end{pmatrix}";
  }

  // the coordinate body j's joint follows (j itself without mimic joints)
  int coordinate_of(int j) const {
    const Coupling* c = model_.coupling();
    return c ? c->coordinate[static_cast<size_t>(j)] : j;
  }
  // true when coordinate k moves body i (the joint of k, or of a body following k, supports i)
  bool moves(int k, int i) const {
    for (int j = i; j >= 0; j = model_.parent(j))
      if (coordinate_of(j) == k) return true;
    return false;
  }

  // "revolute" or "prismatic"
  std::string joint_kind(int i) const {
    return d_.types[static_cast<size_t>(i)] == JointType::revolute ? "revolute" : "prismatic";
  }

  // the title, what the report is, and the sizes of its results
  void preamble() {
    w_.heading(1, "Equations of motion of " + w_.code(model_.name()));
    w_.para(
        "Derived by eldyn from " + w_.code(model_.source()) + " (" + model_.convention() +
        ", n = " + std::to_string(d_.n) + " joints), the textbook way: centre-of-mass Jacobians, " +
        "$M(q)$, $P$ and $g(q)$, the Euler-Lagrange equations, the Christoffel symbols. " +
        (d_.symbolic_parameters ? "The parameters are symbols (their values in the model below)."
                                : "The parameters are the model's numbers (SI units), exact.") +
        " Every expression is exact: polynomials in the sines and cosines of the joint angles, "
        "with $s_i^2 = 1 - c_i^2$ applied, so that an entry shown as 0 is exactly 0.");
    // the sizes
    size_t tm = 0, tg = 0, tc = 0, tC = 0, tt = 0, nz = 0;
    const size_t n = static_cast<size_t>(d_.n);
    for (size_t a = 0; a < n; ++a) {
      tg += Derivation::size(d_.g[a]);
      tt += Derivation::size(d_.tau[a]);
      for (size_t b = 0; b < n; ++b) {
        tm += Derivation::size(d_.M[a][b]);
        tC += Derivation::size(d_.C[a][b]);
        for (size_t k = 0; k < n; ++k) {
          tc += Derivation::size(d_.christoffel[a][b][k]);
          nz += d_.christoffel[a][b][k].is_zero() ? 0 : 1;
        }
      }
    }
    w_.para(
        "Size of the result (terms of the expanded entries; of $C$ and $\\tau$ before "
        "like terms are collected): $M$ " +
        std::to_string(tm) + ", $g$ " + std::to_string(tg) + ", the Christoffel symbols " +
        std::to_string(tc) + " (" + std::to_string(nz) + " of " + std::to_string(n * n * n) +
        " non-zero), $C$ " + std::to_string(tC) + ", $\\tau$ " + std::to_string(tt) + "." +
        (o_.max_terms ? " Entries of more than " + std::to_string(o_.max_terms) +
                            " terms are not printed (" + w_.code(o_.full_command) + " prints all)."
                      : ""));
  }

  // section 1: the coordinates, the mimic joints, the abbreviations, the parameters' values
  void coordinates() {
    w_.heading(2, "1. Generalized coordinates");
    std::vector<std::string> list;
    for (int i = 0; i < d_.n; ++i) {
      const Body& b = model_.coordinate_joint(i);
      list.push_back("$q_{" + idx(i) + "}$: joint " + w_.code(b.joint_name) + ", " + joint_kind(i) +
                     (joint_kind(i) == "revolute" ? " (rad)" : " (m)") + ", moves body " +
                     w_.code(b.name));
    }
    w_.items(list);
    if (model_.has_mimic_joints()) mimic_joints();
    // s_i, c_i and the joint sums
    std::string abbrev =
        "Abbreviations: $s_i = \\sin q_i$, $c_i = \\cos q_i$ for the revolute joints";
    if (!d_.sums.empty()) {
      abbrev += "; for consecutive joints with parallel axes ";
      for (size_t k = 0; k < d_.sums.size(); ++k) {
        const AngleSum& a = d_.sums[k];
        std::string sum;
        for (int j = a.first; j <= a.last; ++j)
          sum += (j > a.first ? " + " : "") + ("q_{" + idx(j) + "}");
        abbrev += (k ? ", " : "") + std::string("$") + a.s.get_TeX_name() + " = \\sin(" + sum +
                  ")$, $" + a.c.get_TeX_name() + " = \\cos(" + sum + ")$";
      }
    }
    w_.para(abbrev + ".");
    if (!d_.parameters.empty()) parameters();
  }

  // theta_j = G q_k + b of the bodies that follow a coordinate
  void mimic_joints() {
    std::vector<std::string> mimics;
    for (const Mimic& m : model_.mimic_joints()) {
      char gain[32], offset[32];
      std::snprintf(gain, sizeof gain, "%g", m.gain);
      std::snprintf(offset, sizeof offset, "%+g", m.total_offset);
      mimics.push_back("joint " + w_.code(m.joint) + " (body " + idx(m.body) + ", " +
                       w_.code(model_.body(m.body).name) + ") follows $q_{" + idx(m.coordinate) +
                       "}$: $\\theta_{" + idx(m.body) + "} = " +
                       (m.gain == 1    ? ""
                        : m.gain == -1 ? "-"
                                       : std::string(gain) + "\\,") +
                       "q_{" + idx(m.coordinate) + "}" +
                       (m.total_offset == 0 ? "" : std::string(offset)) + "$");
    }
    w_.para(
        "Mimic joints: they are not coordinates; each body's joint position $\\theta_j$ "
        "follows one of them, $\\theta = G q + b$, and every quantity below is the "
        "reduced one ($M = G^T M_\\theta G$, $J_i = J_{\\theta,i} G$, $\\tau = G^T "
        "\\tau_\\theta$):");
    w_.items(mimics);
  }

  // the symbolic parameters and their values in the model
  void parameters() {
    std::vector<std::string> ps;
    for (const Parameter& p : d_.parameters) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.10g", p.value);
      ps.push_back("$" + p.symbol.get_TeX_name() + " = " + buf + "$: " + p.meaning);
    }
    w_.para("Parameters (SI units; those that are zero in the model are 0 here):");
    w_.items(ps);
  }

  // section 2: each body's homogeneous transform in its parent's frame
  void frames() {
    w_.heading(2, "2. Frames and transforms");
    w_.para(
        "Body frame $i$ is placed in its parent's frame by the joint's constant offset and "
        "then turned about (revolute) or moved along (prismatic) the joint axis $a_i$. " +
        std::string(model_.convention() == "standard DH"
                        ? "for this standard DH table, body $i$ is DH frame $i-1$ turned by "
                          "$q_i$ (docs/formats.md), so the offsets are the rows' $d$, $a$, "
                          "$\\alpha$. "
                        : "") +
        "The homogeneous transform of body $i$ in its parent's frame:");
    // T = (R_local p_local; 0 1), at the coordinate that moves the body
    for (int i = 0; i < model_.num_bodies(); ++i) {
      const size_t u = static_cast<size_t>(i);
      const int p = model_.parent(i);
      std::vector<std::vector<ex>> T(4, std::vector<ex>(4, ex(0)));
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          T[static_cast<size_t>(r)][static_cast<size_t>(c)] = d_.R_local[u][r][c];
        T[static_cast<size_t>(r)][3] = d_.p_local[u][r];
      }
      T[3][3] = 1;
      const std::string parent = p < 0 ? "0" : idx(p);
      w_.display("{}^{" + parent + "}T_{" + idx(i) + "}(q_{" + idx(coordinate_of(i)) +
                 "}) = " + pmatrix(T));
    }
  }

  // section 3: each body's centre of mass and its Jacobians
  void jacobians() {
    w_.heading(2, "3. Centres of mass and their Jacobians");
    w_.para(
        "$p_{c,i}$ is the centre of mass of body $i$ in the root frame; "
        "$v_{c,i} = J_{v,i}\\,\\dot q$ and $\\omega_i = J_{\\omega,i}\\,\\dot q$, with column $k$ "
        "$z_k \\times (p_{c,i} - o_k)$ and $z_k$ for a revolute joint, $z_k$ and 0 for a "
        "prismatic one, and zero for the joints that do not move body $i$.");
    const size_t n = static_cast<size_t>(d_.n);
    // p_c,i, then J_v,i and J_w,i
    for (int i = 0; i < model_.num_bodies(); ++i) {
      const size_t u = static_cast<size_t>(i);
      w_.para("Body " + idx(i) + " (" + w_.code(model_.body(i).name) + "):");
      std::vector<std::vector<ex>> pc(3, std::vector<ex>(1));
      for (int r = 0; r < 3; ++r) pc[static_cast<size_t>(r)][0] = d_.p_c[u][r];
      w_.display("p_{c," + idx(i) + "} = " + pmatrix(pc));
      // as a matrix when its entries are short, else column by column
      size_t longest = 0;
      for (size_t r = 0; r < 3; ++r)
        for (size_t k = 0; k < n; ++k)
          longest = std::max(longest, Derivation::size(d_.Jv[u][r][k]));
      if (longest <= 3 && n <= 7) {
        w_.display("J_{v," + idx(i) + "} = " + pmatrix(d_.Jv[u]) + ", \\quad J_{\\omega," + idx(i) +
                   "} = " + pmatrix(d_.Jw[u]));
      } else {
        // the columns of the joints that move the body, the others named as zero
        std::string zero;
        for (size_t k = 0; k < n; ++k) {
          if (moves(static_cast<int>(k), i)) {
            std::vector<std::vector<ex>> v(3, std::vector<ex>(1)), om(3, std::vector<ex>(1));
            for (size_t r = 0; r < 3; ++r) v[r][0] = d_.Jv[u][r][k], om[r][0] = d_.Jw[u][r][k];
            w_.display("J_{v," + idx(i) + "}[:, " + idx(static_cast<int>(k)) + "] = " + pmatrix(v) +
                       ", \\quad J_{\\omega," + idx(i) + "}[:, " + idx(static_cast<int>(k)) +
                       "] = " + pmatrix(om));
          } else {
            zero += (zero.empty() ? "" : ", ") + idx(static_cast<int>(k));
          }
        }
        if (!zero.empty())
          w_.para("Columns " + zero + " of $J_{v," + idx(i) + "}$ and $J_{\\omega," + idx(i) +
                  "}$ are zero: those joints do not move body " + idx(i) + ".");
      }
    }
  }

  // the coordinates e depends on: "q_{1}, q_{3}"
  std::string depends(const ex& e) const {
    std::string s;
    for (int k = 0; k < d_.n; ++k) {
      const size_t v = static_cast<size_t>(k);
      const bool has =
          d_.types[v] == JointType::revolute ? (e.has(d_.s[v]) || e.has(d_.c[v])) : e.has(d_.q[v]);
      if (has) s += (s.empty() ? "" : ", ") + ("q_{" + idx(k) + "}");
    }
    return s;
  }

  // section 4: K and M(q)
  void mass_matrix() {
    w_.heading(2, "4. Kinetic energy and the inertia matrix");
    w_.display(
        "K = \\tfrac12\\,\\dot q^T M(q)\\,\\dot q, \\qquad M(q) = \\sum_i m_i\\,J_{v,i}^T "
        "J_{v,i} + J_{\\omega,i}^T R_i I_i R_i^T J_{\\omega,i} + "
        "\\operatorname{diag}(I_{r,i})");
    // the upper triangle, row by row
    const int n = d_.n;
    for (int a = 0; a < n; ++a) {
      std::vector<std::pair<std::string, ex>> row;
      for (int b = a; b < n; ++b)
        row.push_back(
            {"M_{" + sub(d_, {a, b}) + "}", d_.M[static_cast<size_t>(a)][static_cast<size_t>(b)]});
      block(row);
    }
    mass_matrix_properties();
  }

  // M's properties: symmetric (exactly), positive definite (sampled), which joints each entry
  // depends on
  void mass_matrix_properties() {
    const int n = d_.n;
    bool symmetric = true;
    std::vector<std::string> constant, dep;
    // M_ij - M_ji, and the joints of each entry of the upper triangle
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const ex& e = d_.M[static_cast<size_t>(a)][static_cast<size_t>(b)];
        symmetric = symmetric &&
                    (e - d_.M[static_cast<size_t>(b)][static_cast<size_t>(a)]).expand().is_zero();
        if (b < a) continue;
        const std::string on = depends(e);
        (on.empty() ? constant : dep)
            .push_back("$M_{" + sub(d_, {a, b}) + "}$" + (on.empty() ? "" : " on $" + on + "$"));
      }
    const int samples = 200;
    const double smallest = smallest_eigenvalue(samples);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4g", smallest);
    // the three properties as a list
    std::vector<std::string> props;
    props.push_back(std::string(symmetric
                                    ? "symmetric: $M_{ij} - M_{ji}$ is exactly 0 for every entry"
                                    : "NOT symmetric (a bug: please report it)"));
    props.push_back(
        "positive definite: $K > 0$ for $\\dot q \\neq 0$; the smallest eigenvalue of "
        "$M$ at " +
        std::to_string(samples) + " random configurations in the joint limits is " + buf + " (" +
        (smallest > 0 ? "> 0" : "NOT > 0") + ")");
    props.push_back(
        "configuration dependent: " + (dep.empty() ? std::string("no entry") : join(dep)) +
        (constant.empty() ? "" : "; constant: " + join(constant)));
    w_.para("Properties:");
    w_.items(props);
  }

  // positive definite: the smallest eigenvalue of the numeric M at random states (the
  // library's one sampler, identities::random_state: q in the joint limits)
  double smallest_eigenvalue(int samples) const {
    Data data(model_);
    std::mt19937_64 rng(1);
    double smallest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < samples; ++k) {
      const identities::State x = identities::random_state(model_, rng);
      lagrange::mass_matrix(model_, data, x.q);
      smallest = std::min(smallest, identities::smallest_eigenvalue(data.M));
    }
    return smallest;
  }

  // "a, b, c"
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  }

  // section 5: P and g = dP/dq
  void gravity() {
    w_.heading(2, "5. Potential energy and the gravity vector");
    std::string g0;
    for (int r = 0; r < 3; ++r) g0 += (r ? ", " : "") + inline_rhs(d_.gravity[r]);
    w_.display("P = -\\sum_i m_i\\, g_0^T p_{c,i}, \\qquad g_0 = (" + g0 + ")");
    block({{"P", d_.P}});
    // g_k = dP/dq_k
    std::vector<std::pair<std::string, ex>> g;
    for (int k = 0; k < d_.n; ++k)
      g.push_back({"g_{" + idx(k) + "} = \\frac{\\partial P}{\\partial q_{" + idx(k) + "}}",
                   d_.g[static_cast<size_t>(k)]});
    block(g);
  }

  // section 6: L and, per coordinate, dL/dqd_k, its time derivative and dL/dq_k
  void lagrangian() {
    w_.heading(2, "6. The Euler-Lagrange equations");
    w_.display(
        "L = K - P, \\qquad \\frac{d}{dt}\\frac{\\partial L}{\\partial \\dot q_k} - "
        "\\frac{\\partial L}{\\partial q_k} = \\tau_k");
    w_.display(
        "\\frac{\\partial L}{\\partial \\dot q_k} = \\sum_j M_{kj}\\dot q_j, \\quad "
        "\\frac{d}{dt}\\frac{\\partial L}{\\partial \\dot q_k} = \\sum_j M_{kj}\\ddot q_j + "
        "\\sum_{i,j} \\frac{\\partial M_{kj}}{\\partial q_i}\\dot q_i \\dot q_j, \\quad "
        "\\frac{\\partial L}{\\partial q_k} = \\frac12 \\sum_{i,j} \\frac{\\partial "
        "M_{ij}}{\\partial q_k}\\dot q_i\\dot q_j - g_k");
    const size_t n = static_cast<size_t>(d_.n);
    for (size_t k = 0; k < n; ++k) {
      // skip the expansion of what will not be printed anyway
      size_t estimate = 0;
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) estimate += Derivation::size(d_.dM[i][k][j]);
      if (o_.max_terms && estimate > 4 * o_.max_terms) {
        w_.para("$q_{" + idx(static_cast<int>(k)) + "}$: the three expressions have about " +
                std::to_string(estimate) + " terms and are not printed.");
        ++omitted_;
        continue;
      }
      // dL/dqd_k = sum_j M_kj qd_j, d/dt = sum_j M_kj qdd_j + sum_ij dM_kj/dq_i qd_i qd_j,
      // dL/dq_k = 1/2 sum_ij dM_ij/dq_k qd_i qd_j - g_k
      ex p = 0, dt = 0, dq = -d_.g[k];
      for (size_t j = 0; j < n; ++j) {
        p += d_.M[k][j] * d_.qd[j];
        dt += d_.M[k][j] * d_.qdd[j];
        for (size_t i = 0; i < n; ++i) {
          dt += d_.dM[i][k][j] * d_.qd[i] * d_.qd[j];
          dq += d_.dM[k][i][j] * d_.qd[i] * d_.qd[j] / 2;
        }
      }
      const std::string K = idx(static_cast<int>(k));
      block({{"\\frac{\\partial L}{\\partial \\dot q_{" + K + "}}", p.expand()},
             {"\\frac{d}{dt}\\frac{\\partial L}{\\partial \\dot q_{" + K + "}}", dt.expand()},
             {"\\frac{\\partial L}{\\partial q_{" + K + "}}", dq.expand()}});
    }
  }

  // section 7: the non-zero c_ijk, i <= j, grouped by k
  void christoffel() {
    w_.heading(2, "7. Christoffel symbols");
    w_.display(
        "c_{ijk} = \\frac12\\left(\\frac{\\partial M_{kj}}{\\partial q_i} + \\frac{\\partial "
        "M_{ki}}{\\partial q_j} - \\frac{\\partial M_{ij}}{\\partial q_k}\\right) = c_{jik}");
    const size_t n = static_cast<size_t>(d_.n);
    size_t nonzero = 0;
    for (size_t k = 0; k < n; ++k) {
      std::vector<std::pair<std::string, ex>> list;
      for (size_t i = 0; i < n; ++i)
        for (size_t j = i; j < n; ++j)
          if (!d_.christoffel[i][j][k].is_zero()) {
            ++nonzero;
            list.push_back({"c_{" + sub(d_, {int(i), int(j), int(k)}) + "}" +
                                (i != j ? " = c_{" + sub(d_, {int(j), int(i), int(k)}) + "}" : ""),
                            d_.christoffel[i][j][k]});
          }
      block(list);
    }
    w_.para("Non-zero symbols with $i \\le j$: " + std::to_string(nonzero) + "; all others are 0.");
  }

  // section 8: C_kj = sum_i c_ijk qd_i, row by row
  void coriolis() {
    w_.heading(2, "8. The Coriolis matrix");
    w_.display("C_{kj}(q, \\dot q) = \\sum_i c_{ijk}\\,\\dot q_i");
    const size_t n = static_cast<size_t>(d_.n);
    for (size_t k = 0; k < n; ++k) {
      std::vector<std::pair<std::string, ex>> row;
      for (size_t j = 0; j < n; ++j)
        row.push_back({"C_{" + sub(d_, {int(k), int(j)}) + "}", d_.C[k][j]});
      block(row);
    }
  }

  // section 9: tau_f and tau
  void equations() {
    w_.heading(2, "9. The equations of motion");
    w_.display(
        "\\tau = M(q)\\,\\ddot q + C(q, \\dot q)\\,\\dot q + g(q) + \\tau_f(\\dot q) - "
        "\\sum_w J_w^T F_w");
    w_.para(
        "with the friction torque $\\tau_{f,k} = b_k \\dot q_k + f_{c,k}(\\dot q_k) + f_{o,k}$ "
        "(viscous, Coulomb, offset; $[\\dot q_k > 0]$ is 1 when $\\dot q_k > 0$, else 0) and "
        "the reflected rotor inertia $I_{r,k}$ inside $M_{kk}$. An external wrench $F_w = "
        "(f, n)$ at a point of body $b$ adds $-J_w^T F_w$, $J_w$ the point's Jacobian "
        "(built as $J_{v,b}$, $J_{\\omega,b}$ above, with the point for $p_{c,b}$).");
    const size_t n = static_cast<size_t>(d_.n);
    // tau_f,k and tau_k; tau_f only when the model has friction
    std::vector<std::pair<std::string, ex>> f, t;
    for (size_t k = 0; k < n; ++k) {
      f.push_back({"\\tau_{f," + idx(int(k)) + "}", d_.tau_f[k]});
      t.push_back({"\\tau_{" + idx(int(k)) + "}", d_.tau[k]});
    }
    bool frictionless = true;
    for (const auto& e : f) frictionless = frictionless && e.second.is_zero();
    if (frictionless)
      w_.para("This model has no friction: $\\tau_f = 0$.");
    else
      block(f);
    block(t);
    w_.para("(each $\\tau_k$ above is without the external wrenches' $-J_w^T F_w$)");
  }

  // section 10: N = Mdot - 2C, its entries above the diagonal, and N + N^T = 0 checked
  void skew() {
    w_.heading(2, "10. Check: $\\dot M - 2C$ is skew-symmetric");
    w_.display(
        "\\dot M = \\sum_k \\frac{\\partial M}{\\partial q_k}\\dot q_k, \\qquad N = \\dot M - "
        "2C, \\qquad N + N^T = 0");
    const size_t n = static_cast<size_t>(d_.n);
    bool skew = true;
    std::vector<std::pair<std::string, ex>> entries;
    for (size_t k = 0; k < n; ++k)
      for (size_t j = k; j < n; ++j) {
        // N_kj + N_jk expanded: exactly 0
        const ex N = d_.Mdot[k][j] - 2 * d_.C[k][j], Nt = d_.Mdot[j][k] - 2 * d_.C[j][k];
        skew = skew && (N + Nt).expand().is_zero();
        if (j > k)
          entries.push_back(
              {"N_{" + sub(d_, {int(k), int(j)}) + "} = -N_{" + sub(d_, {int(j), int(k)}) + "}",
               N});
      }
    // the verdict
    block(entries);
    w_.para(skew
                ? "Every $N_{kj} + N_{jk}$ expands to exactly 0 (and $N_{kk} = 0$): $\\dot M - 2C$ "
                  "is skew-symmetric, so $x^T (\\dot M - 2C)\\, x = 0$ for every $x$."
                : "$N + N^T$ does NOT vanish: a bug, please report it.");
  }

  const Model& model_;
  const Derivation& d_;
  const ReportOptions& o_;
  Printer print_;
  Writer w_;
  int omitted_ = 0;
};

}  // namespace

std::string report(const Model& model, const Derivation& d, const ReportOptions& options) {
  return Report(model, d, options).run();
}

}  // namespace eldyn::symbolic
