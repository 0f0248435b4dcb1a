// C++ code from the symbolic engine's expressions (include/eldyn/symbolic/codegen.hpp): each
// output nested Horner-like over its variables, the nested trees hash-consed into one graph per
// function, shared nodes emitted as temporaries in dependency order; M and tau also by CRBA and
// RNEA run on the graph (crba_mass_matrix, rnea_tau), the cheaper of the two kept.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <eldyn/error.hpp>
#include <eldyn/symbolic/codegen.hpp>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace eldyn::symbolic {

using GiNaC::ex;

bool is_c_identifier(const std::string& s) {
  if (s.empty()) return false;
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char ch = static_cast<unsigned char>(s[i]);
    const bool alpha = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
    const bool digit = ch >= '0' && ch <= '9';
    if (!(alpha || (i > 0 && digit))) return false;
  }
  return true;
}

std::string c_identifier(const std::string& s) {
  std::string out;
  for (const char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    const bool ok = (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || (u >= '0' && u <= '9');
    out += ok ? ch : '_';
  }
  if (out.empty()) return "robot";
  if (out[0] >= '0' && out[0] <= '9') out.insert(out.begin(), '_');
  return out;
}

namespace {

// a double literal that reads back to the same double: 17 significant digits
std::string literal(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s(buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// One function's expression graph: constants, variables, sums (terms + a constant), products
// (a coefficient times factors), hash-consed by structure.
class Graph {
 public:
  enum Kind { Const, Var, Add, Mul };
  struct Node {
    Kind kind;
    double value = 0;  // Const: the value; Add: the constant term; Mul: the coefficient
    std::string name;  // Var
    std::vector<int> children;
  };

  int constant(double v) { return intern({Const, v, "", {}}); }
  int variable(const std::string& name) { return intern({Var, 0, name, {}}); }

  // a + b
  int add(int a, int b) {
    double c = 0;
    std::vector<int> terms;
    for (const int x : {a, b}) {
      if (nodes_[static_cast<size_t>(x)].kind == Const)
        c += nodes_[static_cast<size_t>(x)].value;
      else
        terms.push_back(x);
    }
    if (terms.empty()) return constant(c);
    if (terms.size() == 1 && c == 0) return terms[0];
    return intern({Add, c, "", terms});
  }

  // v * r, v a variable
  int mul(int v, int r) {
    const Node R = nodes_[static_cast<size_t>(r)];
    if (R.kind == Const) {
      if (R.value == 0) return constant(0);
      return R.value == 1 ? v : intern({Mul, R.value, "", {v}});
    }
    if (R.kind == Mul && R.children.size() == 1)
      return intern({Mul, R.value, "", {v, R.children[0]}});
    if (R.kind == Mul && R.value < 0) {  // the sign outside, where a sum can subtract it
      const int inner = intern({Mul, -R.value, "", R.children});
      return intern({Mul, -1, "", {v, inner}});
    }
    return intern({Mul, 1, "", {v, r}});
  }

  // c x
  int scale(int x, double c) {
    const Node X = nodes_[static_cast<size_t>(x)];
    if (c == 0 || (X.kind == Const && X.value == 0)) return constant(0);
    if (c == 1) return x;
    if (X.kind == Const) return constant(c * X.value);
    if (X.kind == Mul && X.children.size() == 1) {
      if (c * X.value == 1) return X.children[0];
      return intern({Mul, c * X.value, "", X.children});
    }
    return intern({Mul, c, "", {x}});
  }
  // a b, constants folded
  int product(int a, int b) {
    const Node& A = nodes_[static_cast<size_t>(a)];
    const Node& B = nodes_[static_cast<size_t>(b)];
    if (A.kind == Const) return scale(b, A.value);
    if (B.kind == Const) return scale(a, B.value);
    return intern({Mul, 1, "", {std::min(a, b), std::max(a, b)}});
  }
  int sum(int a, int b) {
    // c x + d x = (c + d) x
    const auto split = [&](int x) {
      const Node& X = node(x);
      return X.kind == Mul && X.children.size() == 1
                 ? std::pair<double, int>{X.value, X.children[0]}
                 : std::pair<double, int>{1.0, x};
    };
    const auto [ca, xa] = split(a);
    const auto [cb, xb] = split(b);
    if (xa == xb && node(xa).kind != Const) return scale(xa, ca + cb);
    if (node(a).kind == Const && node(a).value == 0) return b;
    if (node(b).kind == Const && node(b).value == 0) return a;
    if (node(a).kind == Const && node(b).kind == Const)
      return constant(node(a).value + node(b).value);
    return add(std::min(a, b), std::max(a, b));
  }
  int difference(int a, int b) { return sum(a, scale(b, -1)); }

  const Node& node(int i) const { return nodes_[static_cast<size_t>(i)]; }
  size_t size() const { return nodes_.size(); }

 private:
  int intern(const Node& n) {
    std::string key;
    key += static_cast<char>('0' + n.kind);
    key += '|';
    if (n.kind == Var) {
      key += n.name;
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%a", n.value);
      key += buf;
      for (const int c : n.children) {
        key += ',';
        key += std::to_string(c);
      }
    }
    const auto it = table_.find(key);
    if (it != table_.end()) return it->second;
    nodes_.push_back(n);
    const int id = static_cast<int>(nodes_.size()) - 1;
    table_.emplace(std::move(key), id);
    return id;
  }
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> table_;
};

// A variable of the expressions: its GiNaC symbol, its name in the code and, for a sine or
// cosine, the statement that computes it.
struct Variable {
  GiNaC::symbol symbol;
  std::string name;
  std::string definition;  // "" for q[i], qd[i], qdd[i]
  bool trig = false;
};

// An output entry: the array element(s) it is stored in and its expression.
struct Output {
  std::vector<std::string> targets;  // the first computed, the others copied from it
  ex value;
};

// a polynomial: terms of a coefficient and the exponents of the variables
struct Term {
  std::vector<unsigned char> exps;
  double coef = 1;
};
using Poly = std::vector<Term>;

class FunctionBuilder {
 public:
  explicit FunctionBuilder(const std::vector<Variable>& vars) : vars_(vars) {
    for (size_t i = 0; i < vars_.size(); ++i) {
      var_nodes_.push_back(g_.variable(vars_[i].name));
      position_.emplace(vars_[i].symbol, i);
    }
  }

  // the graph of e (expanded), nested over the variables in order: e = a_0 + v (a_1 + v (...))
  // with v the first variable e has and the a_k nested likewise
  int horner(const ex& e) {
    if (e.is_zero()) return g_.constant(0);
    Poly p;
    const auto add_term = [&](const ex& t) {
      Term term{std::vector<unsigned char>(vars_.size(), 0), 1.0};
      const auto factor = [&](const ex& f) {
        if (GiNaC::is_a<GiNaC::numeric>(f)) {
          term.coef *= GiNaC::ex_to<GiNaC::numeric>(f).to_double();
          return;
        }
        const bool pw = GiNaC::is_a<GiNaC::power>(f);
        const ex base = pw ? f.op(0) : f;
        const auto pos = GiNaC::is_a<GiNaC::symbol>(base) ? position_.find(base) : position_.end();
        if (pos == position_.end())
          throw ArgumentError("codegen: an expression is not a polynomial in the coordinates");
        int k = 1;
        if (pw) {
          const ex x = f.op(1);
          if (!GiNaC::is_a<GiNaC::numeric>(x) || !GiNaC::ex_to<GiNaC::numeric>(x).is_pos_integer())
            throw ArgumentError("codegen: an expression is not a polynomial in the coordinates");
          k = GiNaC::ex_to<GiNaC::numeric>(x).to_int();
        }
        term.exps[pos->second] = static_cast<unsigned char>(term.exps[pos->second] + k);
      };
      if (GiNaC::is_a<GiNaC::mul>(t))
        for (size_t i = 0; i < t.nops(); ++i) factor(t.op(i));
      else
        factor(t);
      p.push_back(std::move(term));
    };
    if (GiNaC::is_a<GiNaC::add>(e))
      for (size_t i = 0; i < e.nops(); ++i) add_term(e.op(i));
    else
      add_term(e);
    return horner(std::move(p), 0);
  }

  // the terms of p have no variable before `from`
  int horner(Poly p, size_t from) {
    size_t v = vars_.size();
    for (const Term& t : p)
      for (size_t i = from; i < v; ++i)
        if (t.exps[i]) {
          v = i;
          break;
        }
    if (v == vars_.size()) {  // a constant
      double c = 0;
      for (const Term& t : p) c += t.coef;
      return g_.constant(c);
    }
    std::map<int, Poly> by_degree;
    for (Term& t : p) {
      const int k = t.exps[v];
      t.exps[v] = 0;
      by_degree[k].push_back(std::move(t));
    }
    const int deg = by_degree.rbegin()->first;
    int r = horner(std::move(by_degree[deg]), v + 1);
    for (int k = deg - 1; k >= 0; --k) {
      r = g_.mul(var_nodes_[v], r);
      const auto a = by_degree.find(k);
      if (a != by_degree.end()) r = g_.add(horner(std::move(a->second), v + 1), r);
    }
    return r;
  }

  // the body of the function and its operation counts
  std::string emit(const std::vector<Output>& outputs, OperationCount& ops) {
    std::vector<int> roots;
    for (const Output& o : outputs) roots.push_back(o.value.is_zero() ? -1 : horner(o.value));
    return emit(outputs, roots, ops);
  }

  Graph& graph() { return g_; }

  // the body storing the graph nodes `roots` (-1: 0) into the outputs' targets
  std::string emit(const std::vector<Output>& outputs, const std::vector<int>& roots,
                   OperationCount& ops) {
    refs_.assign(g_.size(), 0);
    std::vector<char> seen(g_.size(), 0);
    std::vector<int> stack;
    for (const int r : roots)
      if (r >= 0) {
        ++refs_[static_cast<size_t>(r)];
        stack.push_back(r);
      }
    std::set<std::string> used;
    while (!stack.empty()) {
      const int id = stack.back();
      stack.pop_back();
      if (seen[static_cast<size_t>(id)]) continue;
      seen[static_cast<size_t>(id)] = 1;
      const Graph::Node& nd = g_.node(id);
      if (nd.kind == Graph::Var) used.insert(nd.name);
      for (const int c : nd.children) {
        ++refs_[static_cast<size_t>(c)];
        stack.push_back(c);
      }
    }
    names_.assign(g_.size(), "");
    defined_.assign(g_.size(), 0);
    ops_ = &ops;
    body_.str("");
    for (const Variable& v : vars_)
      if (!v.definition.empty() && used.count(v.name)) {
        body_ << "  " << v.definition << "\n";
        if (v.trig) ++ops.trig;
      }
    for (size_t i = 0; i < outputs.size(); ++i) {
      const Output& o = outputs[i];
      std::string value = "0.0";
      if (roots[i] >= 0) {
        define(roots[i]);
        value = statement(roots[i]);
      }
      body_ << "  " << o.targets[0] << " = " << value << ";\n";
      for (size_t t = 1; t < o.targets.size(); ++t)
        body_ << "  " << o.targets[t] << " = " << o.targets[0] << ";\n";
    }
    return body_.str();
  }

 private:
  struct Text {
    bool negative = false;  // the value is -text
    std::string text;
    bool sum = false;  // text is a sum: parenthesize it in a product or after a minus
  };

  bool temporary(int id) const {
    const Graph::Node& nd = g_.node(id);
    return (nd.kind == Graph::Add || nd.kind == Graph::Mul) && refs_[static_cast<size_t>(id)] > 1;
  }

  // defines the temporaries id needs (and id itself if it is one), children first
  void define(int id) {
    const Graph::Node& nd = g_.node(id);
    if (nd.kind == Graph::Const || nd.kind == Graph::Var || defined_[static_cast<size_t>(id)])
      return;
    defined_[static_cast<size_t>(id)] = 1;
    for (const int c : nd.children) define(c);
    if (temporary(id)) {
      const std::string value = statement(id, true);
      std::string& t = names_[static_cast<size_t>(id)];
      t = "t";
      t += std::to_string(ops_->temporaries++);
      body_ << "  const double " << names_[static_cast<size_t>(id)] << " = " << value << ";\n";
    }
  }

  // the expression of id as a whole right-hand side
  std::string statement(int id, bool force_render = false) {
    if (g_.node(id).kind == Graph::Const) return literal(g_.node(id).value);
    const Text t = force_render ? render(id) : ref(id);
    if (!t.negative) return t.text;
    ++ops_->adds;  // the negation
    return t.sum ? "-(" + t.text + ")" : "-" + t.text;
  }

  Text ref(int id) {
    const Graph::Node& nd = g_.node(id);
    if (nd.kind == Graph::Var) return {false, nd.name, false};
    if (nd.kind == Graph::Const) return {nd.value < 0, literal(std::abs(nd.value)), false};
    if (!names_[static_cast<size_t>(id)].empty())
      return {false, names_[static_cast<size_t>(id)], false};
    return render(id);
  }

  Text render(int id) {
    const Graph::Node& nd = g_.node(id);
    if (nd.kind == Graph::Mul) {
      bool negative = nd.value < 0;
      std::vector<std::string> parts;
      if (std::abs(nd.value) != 1) parts.push_back(literal(std::abs(nd.value)));
      for (const int c : nd.children) {
        const Text f = ref(c);
        negative = negative != f.negative;
        parts.push_back(f.sum ? "(" + f.text + ")" : f.text);
      }
      std::string s;
      for (size_t i = 0; i < parts.size(); ++i) s += (i ? "*" : "") + parts[i];
      ops_->muls += parts.size() - 1;
      return {negative, s, false};
    }
    // a sum: the positive items first, the constant last
    std::vector<Text> items;
    for (const int c : nd.children) items.push_back(ref(c));
    if (nd.value != 0) items.push_back({nd.value < 0, literal(std::abs(nd.value)), false});
    ops_->adds += items.size() - 1;
    bool any_positive = false;
    for (const Text& t : items) any_positive = any_positive || !t.negative;
    std::string s;
    if (!any_positive) {  // -(a + b + ...)
      for (size_t i = 0; i < items.size(); ++i) s += (i ? " + " : "") + items[i].text;
      return {true, s, items.size() > 1};
    }
    bool first = true;
    for (const bool pass_negative : {false, true})
      for (const Text& t : items) {
        if (t.negative != pass_negative) continue;
        if (first) {
          s += t.text;
          first = false;
        } else if (t.negative) {
          s += " - " + (t.sum ? "(" + t.text + ")" : t.text);
        } else {
          s += " + " + t.text;
        }
      }
    return {false, s, items.size() > 1};
  }

  const std::vector<Variable>& vars_;
  Graph g_;
  std::vector<int> var_nodes_;
  std::unordered_map<ex, size_t, std::hash<ex>, GiNaC::ex_is_equal> position_;
  std::vector<int> refs_;
  std::vector<std::string> names_;
  std::vector<char> defined_;
  OperationCount* ops_ = nullptr;
  std::ostringstream body_;
};

// tau by the recursive Newton-Euler algorithm run on the graph's nodes (Craig's form: body
// axes, moments about the body origin), constants folded and zeros dropped as they arise; the
// transforms, parameters and friction are the derivation's. Returns the n roots of tau.
// 3-vectors and 3 x 3 matrices of graph nodes
struct Algebra {
  Graph& g;
  using V = std::array<int, 3>;
  using R3 = std::array<V, 3>;
  V vadd(const V& a, const V& b) const {
    return V{g.sum(a[0], b[0]), g.sum(a[1], b[1]), g.sum(a[2], b[2])};
  }
  V cross(const V& a, const V& b) const {
    return V{g.difference(g.product(a[1], b[2]), g.product(a[2], b[1])),
             g.difference(g.product(a[2], b[0]), g.product(a[0], b[2])),
             g.difference(g.product(a[0], b[1]), g.product(a[1], b[0]))};
  }
  int dot(const V& a, const V& b) const {
    return g.sum(g.sum(g.product(a[0], b[0]), g.product(a[1], b[1])), g.product(a[2], b[2]));
  }
  V mat(const R3& R, const V& v) const {  // R v
    V out;
    for (int r = 0; r < 3; ++r) out[r] = dot(R[r], v);
    return out;
  }
  V mat_t(const R3& R, const V& v) const {  // R^T v
    V out;
    for (int c = 0; c < 3; ++c) out[c] = dot(V{R[0][c], R[1][c], R[2][c]}, v);
    return out;
  }
  V scaled(const V& a, int x) const {
    return V{g.product(a[0], x), g.product(a[1], x), g.product(a[2], x)};
  }
};

double value(const ex& e) {
  return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double();
}

// M by the composite-rigid-body algorithm run on the graph's nodes, the sum of
// derivation.cpp's M (composite inertias about each body's origin, in its axes; M_ab =
// S_a^T X_ab^* I^c_b S_b), constants folded and zeros dropped. Returns the nodes M[a][b].
std::vector<std::vector<int>> crba_mass_matrix(FunctionBuilder& fb, const Model& model,
                                               const Derivation& d) {
  Graph& g = fb.graph();
  const Algebra A{g};
  using V = Algebra::V;
  using R3 = Algebra::R3;
  const size_t n = static_cast<size_t>(d.n);
  const auto node = [&](const ex& e) { return fb.horner(d.reduce(e)); };
  std::vector<R3> R(n);
  std::vector<V> P(n), axis(n), h(n);
  std::vector<R3> I(n);
  std::vector<double> mass(n);
  for (size_t i = 0; i < n; ++i) {
    double c[3];
    for (int r = 0; r < 3; ++r) c[r] = value(d.com[i][r]);
    const double m = value(d.mass[i]), cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    mass[i] = m;
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        R[i][r][k] = node(d.R_local[i][r][k]);
        I[i][r][k] = g.constant(value(d.inertia[i][r][k]) + m * ((r == k ? cc : 0) - c[r] * c[k]));
      }
      P[i][r] = node(d.p_local[i][r]);
      axis[i][r] = g.constant(value(d.axis[i][r]));
      h[i][r] = g.constant(m * c[r]);
    }
  }
  // children into parents: h' = R h + m p, I' = R I R^T + m(|p|^2 E - p p^T) + 2 (p . Rh) E -
  // Rh p^T - p Rh^T
  for (size_t i = n; i-- > 0;) {
    const int parent = model.parent(static_cast<int>(i));
    if (parent < 0) continue;
    const size_t u = static_cast<size_t>(parent);
    const V Rh = A.mat(R[i], h[i]);
    R3 IRt;  // I R^T: row r = I row r times R^T, i.e. (R I^T)^T ... column k = I R[k]
    for (int k = 0; k < 3; ++k) {
      const V col = A.mat(I[i], R[i][k]);  // (I R^T) column k = I (row k of R)
      for (int r = 0; r < 3; ++r) IRt[r][k] = col[r];
    }
    const int m = g.constant(mass[i]);
    const int pp = A.dot(P[i], P[i]), pRh = A.dot(P[i], Rh);
    for (int r = 0; r < 3; ++r) {
      h[u][r] = g.sum(h[u][r], g.sum(Rh[r], g.product(m, P[i][r])));
      for (int k = 0; k < 3; ++k) {
        const int RIRt = A.dot(R[i][r], V{IRt[0][k], IRt[1][k], IRt[2][k]});
        int t = g.difference(r == k ? pp : g.constant(0), g.product(P[i][r], P[i][k]));
        t = g.sum(RIRt, g.product(m, t));
        if (r == k) t = g.sum(t, g.scale(pRh, 2));
        t = g.difference(t, g.sum(g.product(Rh[r], P[i][k]), g.product(P[i][r], Rh[k])));
        I[u][r][k] = g.sum(I[u][r][k], t);
      }
    }
    mass[u] += mass[i];
  }
  std::vector<std::vector<int>> M(n, std::vector<int>(n, g.constant(0)));
  const auto project = [&](size_t j, const V& f, const V& nm) {
    return A.dot(axis[j], d.types[j] == JointType::revolute ? nm : f);
  };
  for (size_t b = 0; b < n; ++b) {
    V f, nm;
    if (d.types[b] == JointType::revolute) {
      f = A.cross(axis[b], h[b]);
      nm = A.mat(I[b], axis[b]);
    } else {
      f = A.scaled(axis[b], g.constant(mass[b]));
      nm = A.cross(h[b], axis[b]);
    }
    M[b][b] = g.sum(project(b, f, nm), g.constant(value(d.rotor_inertia[b])));
    for (int j = static_cast<int>(b); model.parent(j) >= 0; j = model.parent(j)) {
      const size_t u = static_cast<size_t>(j);
      f = A.mat(R[u], f);
      nm = A.vadd(A.mat(R[u], nm), A.cross(P[u], f));
      const size_t pa = static_cast<size_t>(model.parent(j));
      M[pa][b] = M[b][pa] = project(pa, f, nm);
    }
  }
  return M;
}

std::vector<int> rnea_tau(FunctionBuilder& fb, const Model& model, const Derivation& d) {
  Graph& g = fb.graph();
  using V = std::array<int, 3>;
  using R3 = std::array<V, 3>;
  const size_t n = static_cast<size_t>(d.n);
  const auto node = [&](const ex& e) { return fb.horner(d.reduce(e)); };
  const auto constant = [&](const ex& e) {
    return g.constant(GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double());
  };
  const auto vadd = [&](const V& a, const V& b) {
    return V{g.sum(a[0], b[0]), g.sum(a[1], b[1]), g.sum(a[2], b[2])};
  };
  const auto cross = [&](const V& a, const V& b) {
    return V{g.difference(g.product(a[1], b[2]), g.product(a[2], b[1])),
             g.difference(g.product(a[2], b[0]), g.product(a[0], b[2])),
             g.difference(g.product(a[0], b[1]), g.product(a[1], b[0]))};
  };
  const auto dot = [&](const V& a, const V& b) {
    return g.sum(g.sum(g.product(a[0], b[0]), g.product(a[1], b[1])), g.product(a[2], b[2]));
  };
  const auto mat = [&](const R3& R, const V& v) {  // R v
    V out;
    for (int r = 0; r < 3; ++r) out[r] = dot(R[r], v);
    return out;
  };
  const auto mat_t = [&](const R3& R, const V& v) {  // R^T v
    V out;
    for (int c = 0; c < 3; ++c) out[c] = dot(V{R[0][c], R[1][c], R[2][c]}, v);
    return out;
  };
  const auto scaled = [&](const V& a, int x) {
    return V{g.product(a[0], x), g.product(a[1], x), g.product(a[2], x)};
  };
  const int zero = g.constant(0);
  std::vector<R3> R(n);
  std::vector<V> P(n), axis(n), w(n), wd(n), vd(n), f(n), m(n);
  for (size_t i = 0; i < n; ++i) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) R[i][r][c] = node(d.R_local[i][r][c]);
      P[i][r] = node(d.p_local[i][r]);
      axis[i][r] = constant(d.axis[i][r]);
    }
    const int parent = model.parent(static_cast<int>(i));
    V wp{zero, zero, zero}, wdp = wp, vdp;
    for (int r = 0; r < 3; ++r) vdp[r] = constant(-d.gravity[r]);
    if (parent >= 0) {
      const size_t u = static_cast<size_t>(parent);
      wp = w[u];
      wdp = wd[u];
      vdp = vd[u];
    }
    const V wpi = mat_t(R[i], wp), wdpi = mat_t(R[i], wdp);
    vd[i] = mat_t(R[i], vadd(vadd(vdp, cross(wdp, P[i])), cross(wp, cross(wp, P[i]))));
    const V aqd = scaled(axis[i], fb.horner(d.qd[i])), aqdd = scaled(axis[i], fb.horner(d.qdd[i]));
    if (d.types[i] == JointType::revolute) {
      w[i] = vadd(wpi, aqd);
      wd[i] = vadd(vadd(wdpi, cross(wpi, aqd)), aqdd);
    } else {
      w[i] = wpi;
      wd[i] = wdpi;
      const V cor = cross(w[i], aqd);
      vd[i] = vadd(vadd(vd[i], vadd(cor, cor)), aqdd);
    }
    V c;
    for (int r = 0; r < 3; ++r) c[r] = constant(d.com[i][r]);
    R3 Ic;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) Ic[r][k] = constant(d.inertia[i][r][k]);
    const int mass = constant(d.mass[i]);
    const V acc = vadd(vadd(vd[i], cross(wd[i], c)), cross(w[i], cross(w[i], c)));
    const V F = scaled(acc, mass);
    const V N = vadd(mat(Ic, wd[i]), cross(w[i], mat(Ic, w[i])));
    f[i] = F;
    m[i] = vadd(N, cross(c, F));
  }
  std::vector<int> tau(n);
  for (size_t i = n; i-- > 0;) {
    const int parent = model.parent(static_cast<int>(i));
    const bool revolute = d.types[i] == JointType::revolute;
    int t = dot(axis[i], revolute ? m[i] : f[i]);
    t = g.sum(t, g.product(constant(d.rotor_inertia[i]), fb.horner(d.qdd[i])));
    if (!d.tau_f[i].is_zero()) t = g.sum(t, fb.horner(d.tau_f[i]));
    tau[i] = t;
    if (parent >= 0) {
      const size_t u = static_cast<size_t>(parent);
      const V Rf = mat(R[i], f[i]);
      f[u] = vadd(f[u], Rf);
      m[u] = vadd(m[u], vadd(mat(R[i], m[i]), cross(P[i], Rf)));
    }
  }
  return tau;
}

std::string idx(size_t i) {
  return std::to_string(i);
}

}  // namespace

GeneratedCode generate_cpp(const Model& model, const Derivation& d, const std::string& name,
                           Source source) {
  if (!is_c_identifier(name))
    throw ArgumentError("codegen: name '" + name + "' is not a C identifier");
  if (d.symbolic_parameters)
    throw ArgumentError("codegen: the derivation has symbolic parameters (numbers needed)");
  if (model.has_mimic_joints() || d.n != model.n())
    throw ArgumentError(
        "codegen: the derivation is not of this model (or the model has mimic "
        "joints, which the symbolic engine does not derive)");
  const size_t n = static_cast<size_t>(d.n);
  // the variables, outermost first: qdd, qd, the Coulomb indicators, then joint by joint
  std::vector<Variable> qdd, qd, coulomb, joints;
  for (size_t i = 0; i < n; ++i) {
    const std::string k = idx(i + 1), q = "q[" + idx(i) + "]", v = "qd[" + idx(i) + "]";
    qdd.push_back({d.qdd[i], "qdd[" + idx(i) + "]", "", false});
    qd.push_back({d.qd[i], v, "", false});
    coulomb.push_back({d.coulomb[i].sign, "sgn" + k,
                       "const double sgn" + k + " = (" + v + " > 0) - (" + v + " < 0);", false});
    coulomb.push_back({d.coulomb[i].positive, "pos" + k,
                       "const double pos" + k + " = " + v + " > 0 ? 1.0 : 0.0;", false});
    coulomb.push_back({d.coulomb[i].negative, "neg" + k,
                       "const double neg" + k + " = " + v + " < 0 ? 1.0 : 0.0;", false});
    if (d.types[i] == JointType::revolute) {
      joints.push_back({d.c[i], "c" + k, "const double c" + k + " = std::cos(" + q + ");", true});
      joints.push_back({d.s[i], "s" + k, "const double s" + k + " = std::sin(" + q + ");", true});
    } else {
      joints.push_back({d.q[i], q, "", false});
    }
  }
  const auto concat = [](std::initializer_list<const std::vector<Variable>*> parts) {
    std::vector<Variable> out;
    for (const auto* p : parts) out.insert(out.end(), p->begin(), p->end());
    return out;
  };
  const std::vector<Variable> v_q = joints, v_qd = concat({&qd, &joints}),
                              v_all = concat({&qdd, &qd, &coulomb, &joints});
  const auto at = [&](const char* a, size_t i, size_t j) {
    return std::string(a) + "[" + idx(i * n + j) + "]";
  };

  struct Spec {
    const char* suffix;
    const char* args;
    const char* what;
    const std::vector<Variable>* vars;
    std::vector<Output> outputs;
  };
  std::vector<Spec> specs;
  {
    Spec s{"mass_matrix",
           "const double* q, double* M",
           "M(q), row-major, rotor inertia included",
           &v_q,
           {}};
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i; j < n; ++j) {
        Output o{{at("M", i, j)}, d.M[i][j]};
        if (j != i) o.targets.push_back(at("M", j, i));
        s.outputs.push_back(o);
      }
    specs.push_back(s);
  }
  {
    Spec s{"coriolis_matrix",
           "const double* q, const double* qd, double* C",
           "C(q, qd), row-major, C_kj = sum_i c_ijk qd_i",
           &v_qd,
           {}};
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < n; ++j) s.outputs.push_back({{at("C", k, j)}, d.reduce(d.C[k][j])});
    specs.push_back(s);
  }
  {
    Spec s{"gravity", "const double* q, double* g", "g(q) = dP/dq", &v_q, {}};
    for (size_t k = 0; k < n; ++k) s.outputs.push_back({{"g[" + idx(k) + "]"}, d.g[k]});
    specs.push_back(s);
  }
  {
    Spec s{"inverse_dynamics",
           "const double* q, const double* qd, const double* qdd, double* tau",
           "tau = M qdd + C qd + g + tau_f(qd), friction and rotor inertia included",
           &v_all,
           {}};
    for (size_t k = 0; k < n; ++k)
      s.outputs.push_back({{"tau[" + idx(k) + "]"}, d.reduce(d.tau[k])});
    specs.push_back(s);
  }
  {
    Spec s{"christoffel",
           "const double* q, double* c",
           "c[(i n + j) n + k] = c_ijk = c_jik",
           &v_q,
           {}};
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i; j < n; ++j)
        for (size_t k = 0; k < n; ++k) {
          Output o{{"c[" + idx((i * n + j) * n + k) + "]"}, d.christoffel[i][j][k]};
          if (j != i) o.targets.push_back("c[" + idx((j * n + i) * n + k) + "]");
          s.outputs.push_back(o);
        }
    specs.push_back(s);
  }

  GeneratedCode code;
  code.name = name;
  code.n = d.n;
  std::ostringstream h, src;
  h << "// " << name << ".h: the dynamics of a " << n
    << "-joint robot, generated by `eldyn codegen` (docs/derive.md).\n"
    << "// Plain C/C++, no allocation; matrices row-major; q, qd, qdd of " << n
    << " values (rad, m).\n"
    << "//   M(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) = tau\n"
    << "#ifndef " << name << "_H\n#define " << name << "_H\n\n"
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
    << "enum { " << name << "_dof = " << n << " };\n\n";
  src << "// " << name << ".cpp: generated by `eldyn codegen` (docs/derive.md); plain C++17.\n"
      << "#include \"" << name << ".h\"\n\n#include <cmath>\n";
  for (const Spec& s : specs) {
    FunctionBuilder fb(*s.vars);
    OperationCount ops;
    std::string body = fb.emit(s.outputs, ops);
    std::string what = s.what;
    // M and tau: the composite-rigid-body and the recursive Newton-Euler algorithm on symbols,
    // when they are asked for or cheaper than the closed form
    const std::string suffix = s.suffix;
    if (suffix == "mass_matrix" || suffix == "inverse_dynamics") {
      const bool crba = suffix == "mass_matrix";
      std::string from = "; from the closed form";
      if (source != Source::closed_form) {
        FunctionBuilder rb(*s.vars);
        OperationCount rops;
        std::vector<int> roots;
        if (crba) {
          const std::vector<std::vector<int>> Mn = crba_mass_matrix(rb, model, d);
          for (size_t i = 0; i < n; ++i)
            for (size_t j = i; j < n; ++j) roots.push_back(Mn[i][j]);
        } else {
          roots = rnea_tau(rb, model, d);
        }
        std::string rbody = rb.emit(s.outputs, roots, rops);
        if (source == Source::recursive || rops.adds + rops.muls < ops.adds + ops.muls) {
          body = std::move(rbody);
          ops = rops;
          from = crba ? "; from the composite-rigid-body algorithm on symbols"
                      : "; from the recursive Newton-Euler algorithm on symbols";
        }
      }
      what += from;
    }
    const std::string fn = name + "_" + s.suffix;
    code.functions.push_back({fn, ops});
    h << "/// " << s.what << "\n"
      << "void " << fn << "(" << s.args << ");\n";
    src << "\n// " << what << "\n// operations: " << ops.adds << " adds, " << ops.muls << " muls, "
        << ops.trig << " sin/cos, " << ops.temporaries << " temporaries\n"
        << "void " << fn << "(" << s.args << ") {\n";
    const std::string args(s.args);
    for (const char* a : {"qdd", "qd", "q"}) {
      const std::string decl = std::string("const double* ") + a + ",";
      if (args.find(decl) != std::string::npos &&
          body.find(std::string(a) + "[") == std::string::npos)
        src << "  (void)" << a << ";  // not needed by this model\n";
    }
    src << body << "}\n";
  }
  h << "\n#ifdef __cplusplus\n}  // extern \"C\"\n#endif\n\n#endif  // " << name << "_H\n";
  code.header = h.str();
  code.source = src.str();
  return code;
}

}  // namespace eldyn::symbolic
