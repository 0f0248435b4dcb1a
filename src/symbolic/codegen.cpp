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
#include <functional>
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
  V minus(const V& a, const V& b) const {
    return V{g.difference(a[0], b[0]), g.difference(a[1], b[1]), g.difference(a[2], b[2])};
  }
  V half(const V& a) const { return V{g.scale(a[0], 0.5), g.scale(a[1], 0.5), g.scale(a[2], 0.5)}; }
};

double value(const ex& e) {
  return GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double();
}

// A body's inertia about its frame's origin, in its axes (graph nodes): mass m, first moment
// h = m c and rotational inertia I; also the shape of its time derivative (m = 0).
struct BodyInertia {
  int m;
  Algebra::V h;
  Algebra::R3 I;
};

// B += the child's inertia-shaped quantity C seen from its parent (R, p: the child's frame in
// the parent's): h' = R h + m p, I' = R I R^T + m(|p|^2 E - p p^T) + 2 (p . Rh) E - Rh p^T -
// p Rh^T
void add_to_parent(const Algebra& A, BodyInertia& B, const BodyInertia& C, const Algebra::R3& R,
                   const Algebra::V& P) {
  Graph& g = A.g;
  const Algebra::V Rh = A.mat(R, C.h);
  Algebra::R3 IRt;  // I R^T: column k = I (row k of R)
  for (int k = 0; k < 3; ++k) {
    const Algebra::V col = A.mat(C.I, R[k]);
    for (int r = 0; r < 3; ++r) IRt[r][k] = col[r];
  }
  const int pp = A.dot(P, P), pRh = A.dot(P, Rh);
  for (int r = 0; r < 3; ++r) {
    B.h[r] = g.sum(B.h[r], g.sum(Rh[r], g.product(C.m, P[r])));
    for (int k = r; k < 3; ++k) {  // symmetric: the upper triangle, mirrored
      const int RIRt = A.dot(R[r], Algebra::V{IRt[0][k], IRt[1][k], IRt[2][k]});
      int t = g.difference(r == k ? pp : g.constant(0), g.product(P[r], P[k]));
      t = g.sum(RIRt, g.product(C.m, t));
      if (r == k) t = g.sum(t, g.scale(pRh, 2));
      t = g.difference(t, g.sum(g.product(Rh[r], P[k]), g.product(P[r], Rh[k])));
      B.I[r][k] = B.I[k][r] = g.sum(B.I[r][k], t);
    }
  }
  B.m = g.sum(B.m, C.m);
}

// The derivation's local transforms (R_i, p_i: frame i in its parent's; entries nested), joint
// axes and each body's own inertia about its origin, as graph nodes.
struct Bodies {
  std::vector<Algebra::R3> R;
  std::vector<Algebra::V> P, axis;
  std::vector<BodyInertia> I;
};

Bodies bodies(FunctionBuilder& fb, const Derivation& d) {
  Graph& g = fb.graph();
  const size_t n = static_cast<size_t>(d.n);
  // numbers fold into constants; symbolic parameters are variables of the graph
  const auto node = [&](const ex& e) { return fb.horner(d.reduce(e)); };
  Bodies b{std::vector<Algebra::R3>(n), std::vector<Algebra::V>(n), std::vector<Algebra::V>(n),
           std::vector<BodyInertia>(n)};
  for (size_t i = 0; i < n; ++i) {
    const Vec3& c = d.com[i];
    const ex& m = d.mass[i];
    const ex cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    b.I[i].m = node(m);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) {
        b.R[i][r][k] = node(d.R_local[i][r][k]);
        // about the body's origin: I_c + m (|c|^2 E - c c^T)
        b.I[i].I[r][k] = node(d.inertia[i][r][k] + m * ((r == k ? cc : ex(0)) - c[r] * c[k]));
      }
      b.P[i][r] = node(d.p_local[i][r]);
      b.axis[i][r] = g.constant(value(d.axis[i][r]));
      b.I[i].h[r] = node(m * c[r]);
    }
  }
  return b;
}

// The composite inertias IC_i (body i and everything below it, about its origin, in its
// axes): children into parents.
std::vector<BodyInertia> composite_inertias(const Algebra& A, const Model& model, const Bodies& B) {
  std::vector<BodyInertia> IC = B.I;
  for (size_t i = IC.size(); i-- > 0;) {
    const int parent = model.parent(static_cast<int>(i));
    if (parent >= 0) add_to_parent(A, IC[static_cast<size_t>(parent)], IC[i], B.R[i], B.P[i]);
  }
  return IC;
}

// M by the composite-rigid-body algorithm run on the graph's nodes, the sum of
// derivation.cpp's M (composite inertias about each body's origin, in its axes; M_ab =
// S_a^T X_ab^* I^c_b S_b), constants folded and zeros dropped. Returns the nodes M[a][b].
std::vector<std::vector<int>> crba_mass_matrix(FunctionBuilder& fb, const Model& model,
                                               const Derivation& d) {
  Graph& g = fb.graph();
  const Algebra A{g};
  using V = Algebra::V;
  const size_t n = static_cast<size_t>(d.n);
  const Bodies B = bodies(fb, d);
  const std::vector<Algebra::R3>& R = B.R;
  const std::vector<V>&P = B.P, &axis = B.axis;
  const std::vector<BodyInertia> Ic = composite_inertias(A, model, B);
  std::vector<std::vector<int>> M(n, std::vector<int>(n, g.constant(0)));
  const auto project = [&](size_t j, const V& f, const V& nm) {
    return A.dot(axis[j], d.types[j] == JointType::revolute ? nm : f);
  };
  for (size_t b = 0; b < n; ++b) {
    V f, nm;
    if (d.types[b] == JointType::revolute) {
      f = A.cross(axis[b], Ic[b].h);
      nm = A.mat(Ic[b].I, axis[b]);
    } else {
      f = A.scaled(axis[b], Ic[b].m);
      nm = A.cross(Ic[b].h, axis[b]);
    }
    M[b][b] = g.sum(project(b, f, nm), fb.horner(d.rotor_inertia[b]));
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

// Spatial motion (w, u: angular velocity, velocity of the frame's origin) and force (n: moment
// about the origin, f) vectors of graph nodes, in one body's axes.
struct Motion3 {
  Algebra::V w, u;
};
struct Force3 {
  Algebra::V n, f;
};

// Spatial algebra on them, in one body's axes.
struct Spatial {
  const Algebra& A;
  // I v = (I w + h x u, w x h + m u)
  Force3 apply(const BodyInertia& I, const Motion3& v) const {
    return {A.vadd(A.mat(I.I, v.w), A.cross(I.h, v.u)),
            A.vadd(A.cross(v.w, I.h), A.scaled(v.u, I.m))};
  }
  // a x b
  Motion3 cross(const Motion3& a, const Motion3& b) const {
    return {A.cross(a.w, b.w), A.vadd(A.cross(a.w, b.u), A.cross(a.u, b.w))};
  }
  // a x* f = (w x n + u x f, w x f)
  Force3 cross(const Motion3& a, const Force3& f) const {
    return {A.vadd(A.cross(a.w, f.n), A.cross(a.u, f.f)), A.cross(a.w, f.f)};
  }
  Force3 sum(const Force3& a, const Force3& b) const {
    return {A.vadd(a.n, b.n), A.vadd(a.f, b.f)};
  }
  // m . f = w . n + u . f
  int dot(const Motion3& m, const Force3& f) const {
    return A.g.sum(A.dot(m.w, f.n), A.dot(m.u, f.f));
  }
  // a child's force in its parent's axes (R, p: the child's frame there): (R n + p x R f, R f)
  Force3 up(const Force3& F, const Algebra::R3& R, const Algebra::V& p) const {
    const Algebra::V f = A.mat(R, F.f);
    return {A.vadd(A.mat(R, F.n), A.cross(p, f)), f};
  }
  // a parent's motion in its child's axes: (R^T w, R^T (u + w x p))
  Motion3 down(const Motion3& m, const Algebra::R3& R, const Algebra::V& p) const {
    return {A.mat_t(R, m.w), A.mat_t(R, A.vadd(m.u, A.cross(m.w, p)))};
  }
};

// C by Echeandia & Wensing's Algorithm 1 (the numeric one is src/recursive/coriolis.cpp) in
// body coordinates on the graph's nodes: v_i, Sdot_i = v_i x S_i root to leaves; leaves to
// root the composites IC_j, dIC_j/dt and hC_j = sum I_k v_k, and F1 = IC_j Sdot_j + BC_j S_j,
// F2 = IC_j S_j, F3 = BC_j^T S_j (BC_j S_j, BC_j^T S_j = 1/2 dIC_j/dt S_j +- 1/2 S_j x* hC_j),
// carried to every ancestor i: C_ij = S_i . F1, C_ji = Sdot_i . F2 + S_i . F3. Returns the
// nodes C[k][j].
std::vector<std::vector<int>> coriolis_matrix_recursive(FunctionBuilder& fb, const Model& model,
                                                        const Derivation& d) {
  Graph& g = fb.graph();
  const Algebra A{g};
  using V = Algebra::V;
  const size_t n = static_cast<size_t>(d.n);
  const Bodies B = bodies(fb, d);
  const int zero = g.constant(0);
  const V O{zero, zero, zero};
  const auto revolute = [&](size_t i) { return d.types[i] == JointType::revolute; };
  const auto S = [&](size_t i) {
    return revolute(i) ? Motion3{B.axis[i], O} : Motion3{O, B.axis[i]};
  };
  const Spatial X{A};
  // dI/dt of I moving with v: m' = 0, h' = w x h + m u, I' = [w] I - I [w] - [u][h] - [h][u]
  // = X + X^T - u h^T - h u^T + 2 (u . h) E with X = [w] I (column k: w x I e_k; I symmetric)
  const auto rate = [&](const BodyInertia& I, const Motion3& v) {
    BodyInertia out{zero, A.vadd(A.cross(v.w, I.h), A.scaled(v.u, I.m)), {}};
    const int uh2 = g.scale(A.dot(v.u, I.h), 2);
    Algebra::R3 X;
    for (int k = 0; k < 3; ++k) {
      const V c = A.cross(v.w, V{I.I[0][k], I.I[1][k], I.I[2][k]});
      for (int r = 0; r < 3; ++r) X[r][k] = c[static_cast<size_t>(r)];
    }
    for (int r = 0; r < 3; ++r)
      for (int k = r; k < 3; ++k) {
        int t = g.difference(g.sum(X[r][k], X[k][r]),
                             g.sum(g.product(v.u[r], I.h[k]), g.product(I.h[r], v.u[k])));
        if (r == k) t = g.sum(t, uh2);
        out.I[r][k] = out.I[k][r] = t;
      }
    return out;
  };
  // root to leaves: v_i = X_i v_p + S_i qd_i, Sdot_i = v_i x S_i, each body's I, dI/dt, I v
  std::vector<Motion3> v(n), Sdot(n);
  const std::vector<BodyInertia> IC = composite_inertias(A, model, B);
  std::vector<BodyInertia> ICdot(n);
  std::vector<Force3> hC(n);
  for (size_t i = 0; i < n; ++i) {
    const int parent = model.parent(static_cast<int>(i));
    Motion3 vi =
        parent < 0 ? Motion3{O, O} : X.down(v[static_cast<size_t>(parent)], B.R[i], B.P[i]);
    const V aqd = A.scaled(B.axis[i], fb.horner(d.qd[i]));
    (revolute(i) ? vi.w : vi.u) = A.vadd(revolute(i) ? vi.w : vi.u, aqd);
    v[i] = vi;
    Sdot[i] = X.cross(vi, S(i));
    ICdot[i] = rate(B.I[i], vi);
    hC[i] = X.apply(B.I[i], vi);
  }
  std::vector<std::vector<int>> C(n, std::vector<int>(n, zero));
  for (size_t j = n; j-- > 0;) {
    const Motion3 Sj = S(j);
    // A = 1/2 dIC_j/dt S_j, B = 1/2 S_j x* hC_j = 1/2 (a_w x n + a_u x f, a_w x f)
    const Force3 Ah = X.apply(ICdot[j], Sj), Bh = X.cross(Sj, hC[j]);
    const Force3 a{A.half(Ah.n), A.half(Ah.f)}, b{A.half(Bh.n), A.half(Bh.f)};
    Force3 F1 = X.sum(X.sum(X.apply(IC[j], Sdot[j]), a), b), F2 = X.apply(IC[j], Sj),
           F3{A.minus(a.n, b.n), A.minus(a.f, b.f)};
    C[j][j] = X.dot(Sj, F1);
    for (int c = static_cast<int>(j); model.parent(c) >= 0; c = model.parent(c)) {
      const size_t cu = static_cast<size_t>(c), i = static_cast<size_t>(model.parent(c));
      F1 = X.up(F1, B.R[cu], B.P[cu]);
      F2 = X.up(F2, B.R[cu], B.P[cu]);
      F3 = X.up(F3, B.R[cu], B.P[cu]);
      C[i][j] = X.dot(S(i), F1);
      C[j][i] = g.sum(X.dot(Sdot[i], F2), X.dot(S(i), F3));
    }
    // dIC_p/dt += dIC_j/dt, hC_p += hC_j (IC: composite_inertias)
    const int parent = model.parent(static_cast<int>(j));
    if (parent < 0) continue;
    const size_t p = static_cast<size_t>(parent);
    add_to_parent(A, ICdot[p], ICdot[j], B.R[j], B.P[j]);
    hC[p] = X.sum(hC[p], X.up(hC[j], B.R[j], B.P[j]));
  }
  return C;
}

// The Christoffel symbols by Echeandia & Wensing's Algorithm 2 (the numeric one is
// src/recursive/christoffel.cpp) in body coordinates on the graph's nodes: for every body d,
// in d's axes, its ancestors' axes S_m (carried down the tree, S_m in d = X_d S_m in d's
// parent), F = IC_d S_d and per ancestor G_m = IC_d S_m, T_m = S_m x S_d, P_m = S_m x* F; for
// ancestors i = chain[a], j = chain[b], a <= b: Y = T_a . G_b + T_b . G_a, Q = S_j . P_a and
// c_ijd = c_jid = -(Y + Q)/2, c_idj = c_dij = (Y + Q)/2 (j != d), c_jdi = c_dji = (Y - Q)/2
// (a < b). Returns the nodes c[i][j][k] = c_ijk.
std::vector<std::vector<std::vector<int>>> christoffel_recursive(FunctionBuilder& fb,
                                                                 const Model& model,
                                                                 const Derivation& d) {
  Graph& g = fb.graph();
  const Algebra A{g};
  using V = Algebra::V;
  const size_t n = static_cast<size_t>(d.n);
  const Bodies B = bodies(fb, d);
  const std::vector<BodyInertia> IC = composite_inertias(A, model, B);
  const int zero = g.constant(0);
  const V O{zero, zero, zero};
  const Spatial X{A};
  // S[d]: the axes of d's ancestors, root first, d last, in d's axes
  std::vector<std::vector<Motion3>> S(n);
  std::vector<std::vector<size_t>> chain(n);
  for (size_t i = 0; i < n; ++i) {
    const int parent = model.parent(static_cast<int>(i));
    if (parent >= 0) {
      const size_t p = static_cast<size_t>(parent);
      chain[i] = chain[p];
      for (const Motion3& m : S[p]) S[i].push_back(X.down(m, B.R[i], B.P[i]));
    }
    chain[i].push_back(i);
    S[i].push_back(d.types[i] == JointType::revolute ? Motion3{B.axis[i], O}
                                                     : Motion3{O, B.axis[i]});
  }
  std::vector<std::vector<std::vector<int>>> c(
      n, std::vector<std::vector<int>>(n, std::vector<int>(n, zero)));
  for (size_t k = 0; k < n; ++k) {
    const std::vector<Motion3>& Sk = S[k];
    const size_t L = Sk.size();
    const Force3 F = X.apply(IC[k], Sk[L - 1]);
    std::vector<Force3> G(L), P(L);
    std::vector<Motion3> T(L);
    for (size_t a = 0; a < L; ++a) {
      G[a] = X.apply(IC[k], Sk[a]);
      T[a] = X.cross(Sk[a], Sk[L - 1]);
      P[a] = X.cross(Sk[a], F);
    }
    for (size_t b = 0; b < L; ++b)
      for (size_t a = 0; a <= b; ++a) {
        const size_t i = chain[k][a], j = chain[k][b];
        const int Y = g.sum(X.dot(T[a], G[b]), X.dot(T[b], G[a])), Q = X.dot(Sk[b], P[a]);
        const int R = g.sum(Y, Q);
        c[i][j][k] = c[j][i][k] = g.scale(R, -0.5);
        if (b + 1 < L) c[i][k][j] = c[k][i][j] = g.scale(R, 0.5);
        if (a < b) c[j][k][i] = c[k][j][i] = g.scale(g.difference(Y, Q), 0.5);
      }
  }
  return c;
}

// g by the composite inertias (RNEA at rest): the base's acceleration a_0 = -g0 carried into
// each body's axes, a_i = R_i^T a_p, and g_j = S_j . IC_j (0, a_j), IC_j (0, a) = (h x a, m a)
// with h and m of the composite. Returns the n nodes g_j.
std::vector<int> gravity_recursive(FunctionBuilder& fb, const Model& model, const Derivation& d) {
  Graph& g = fb.graph();
  const Algebra A{g};
  const size_t n = static_cast<size_t>(d.n);
  const Bodies B = bodies(fb, d);
  const std::vector<BodyInertia> IC = composite_inertias(A, model, B);
  std::vector<Algebra::V> a(n);
  std::vector<int> out(n);
  for (size_t i = 0; i < n; ++i) {
    const int parent = model.parent(static_cast<int>(i));
    Algebra::V ap;
    for (int r = 0; r < 3; ++r) ap[static_cast<size_t>(r)] = fb.horner(-d.gravity[r]);
    a[i] = A.mat_t(B.R[i], parent < 0 ? ap : a[static_cast<size_t>(parent)]);
    out[i] = d.types[i] == JointType::revolute ? A.dot(B.axis[i], A.cross(IC[i].h, a[i]))
                                               : A.dot(B.axis[i], A.scaled(a[i], IC[i].m));
  }
  return out;
}

// tau by the recursive Newton-Euler algorithm run on the graph's nodes (Craig's form: body
// axes, moments about the body origin), constants folded and zeros dropped as they arise; the
// transforms, parameters and friction are the derivation's. Returns the n roots of tau.
std::vector<int> rnea_tau(FunctionBuilder& fb, const Model& model, const Derivation& d) {
  Graph& g = fb.graph();
  using V = std::array<int, 3>;
  using R3 = std::array<V, 3>;
  const size_t n = static_cast<size_t>(d.n);
  const auto node = [&](const ex& e) { return fb.horner(d.reduce(e)); };
  // a parameter: a constant, or with symbolic parameters a polynomial in them
  const auto constant = [&](const ex& e) { return fb.horner(d.reduce(e)); };
  const Algebra A{g};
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
    const V wpi = A.mat_t(R[i], wp), wdpi = A.mat_t(R[i], wdp);
    vd[i] = A.mat_t(R[i], A.vadd(A.vadd(vdp, A.cross(wdp, P[i])), A.cross(wp, A.cross(wp, P[i]))));
    const V aqd = A.scaled(axis[i], fb.horner(d.qd[i])),
            aqdd = A.scaled(axis[i], fb.horner(d.qdd[i]));
    if (d.types[i] == JointType::revolute) {
      w[i] = A.vadd(wpi, aqd);
      wd[i] = A.vadd(A.vadd(wdpi, A.cross(wpi, aqd)), aqdd);
    } else {
      w[i] = wpi;
      wd[i] = wdpi;
      const V cor = A.cross(w[i], aqd);
      vd[i] = A.vadd(A.vadd(vd[i], A.vadd(cor, cor)), aqdd);
    }
    V c;
    for (int r = 0; r < 3; ++r) c[r] = constant(d.com[i][r]);
    R3 Ic;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) Ic[r][k] = constant(d.inertia[i][r][k]);
    const int mass = constant(d.mass[i]);
    const V acc = A.vadd(A.vadd(vd[i], A.cross(wd[i], c)), A.cross(w[i], A.cross(w[i], c)));
    const V F = A.scaled(acc, mass);
    const V N = A.vadd(A.mat(Ic, wd[i]), A.cross(w[i], A.mat(Ic, w[i])));
    f[i] = F;
    m[i] = A.vadd(N, A.cross(c, F));
  }
  std::vector<int> tau(n);
  for (size_t i = n; i-- > 0;) {
    const int parent = model.parent(static_cast<int>(i));
    const bool revolute = d.types[i] == JointType::revolute;
    int t = A.dot(axis[i], revolute ? m[i] : f[i]);
    t = g.sum(t, g.product(constant(d.rotor_inertia[i]), fb.horner(d.qdd[i])));
    if (!d.tau_f[i].is_zero()) t = g.sum(t, fb.horner(d.tau_f[i]));
    tau[i] = t;
    if (parent >= 0) {
      const size_t u = static_cast<size_t>(parent);
      const V Rf = A.mat(R[i], f[i]);
      f[u] = A.vadd(f[u], Rf);
      m[u] = A.vadd(m[u], A.vadd(A.mat(R[i], m[i]), A.cross(P[i], Rf)));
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
  if (d.n != model.n() || d.R_local.size() != static_cast<size_t>(model.num_bodies()))
    throw ArgumentError("codegen: the derivation is not of this model");
  // mimic joints: the closed forms (reduced with G by the derivation); the recursive
  // algorithms on symbols run on the bodies and do not reduce with G
  const bool mimic = model.has_mimic_joints();
  if (mimic && (source == Source::recursive || d.christoffel.empty()))
    throw ArgumentError(
        "codegen: " + model.source() +
        " has mimic joints: its code comes from the closed forms only (Source::closed_form or "
        "cheaper, with the closed-form dynamics)");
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
  // symbolic parameters: p[k], innermost (the coefficients of each monomial of the state are
  // polynomials in them)
  std::vector<Variable> params;
  for (size_t k = 0; k < d.parameters.size(); ++k)
    params.push_back({d.parameters[k].symbol, "p[" + idx(k) + "]", "", false});
  const std::vector<Variable> v_q = concat({&joints, &params}),
                              v_qd = concat({&qd, &joints, &params}),
                              v_all = concat({&qdd, &qd, &coulomb, &joints, &params});
  // with symbolic parameters every function takes p after the state: (q, [qd, qdd,] p, out...)
  const bool symbolic = !params.empty();
  const auto signature = [symbolic](const std::string& args) {
    const size_t out = args.find(", double*");
    return symbolic && out != std::string::npos
               ? args.substr(0, out) + ", const double* p" + args.substr(out)
               : args;
  };
  const auto at = [&](const char* a, size_t i, size_t j) {
    return std::string(a) + "[" + idx(i * n + j) + "]";
  };

  // a function: its outputs' closed forms and, where there is one, the recursive algorithm
  // on symbols that gives the same outputs (the cheaper of the two is emitted)
  struct Spec {
    const char* suffix;
    const char* args;
    const char* what;
    const std::vector<Variable>* vars;
    std::vector<Output> outputs;
    std::function<std::vector<int>(FunctionBuilder&)> recursive = {};
    const char* algorithm = "";
  };
  // the roots of M's upper triangle, C (row by row) and g, as the outputs list them
  const auto upper = [n](const std::vector<std::vector<int>>& X) {
    std::vector<int> r;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i; j < n; ++j) r.push_back(X[i][j]);
    return r;
  };
  const auto full = [n](const std::vector<std::vector<int>>& X) {
    std::vector<int> r;
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < n; ++j) r.push_back(X[k][j]);
    return r;
  };
  const auto M_recursive = [&](FunctionBuilder& b) { return upper(crba_mass_matrix(b, model, d)); };
  const auto C_recursive = [&](FunctionBuilder& b) {
    return full(coriolis_matrix_recursive(b, model, d));
  };
  const auto g_recursive = [&](FunctionBuilder& b) { return gravity_recursive(b, model, d); };
  const auto M_outputs = [&] {
    std::vector<Output> out;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i; j < n; ++j) {
        Output o{{at("M", i, j)}, d.M[i][j]};
        if (j != i) o.targets.push_back(at("M", j, i));
        out.push_back(o);
      }
    return out;
  };
  // without the closed-form dynamics (DerivationOptions::closed_form_dynamics) C, tau and
  // c_ijk come from the recursions alone: their outputs have no closed form
  const bool closed = !d.christoffel.empty();
  const auto C_outputs = [&] {
    std::vector<Output> out;
    for (size_t k = 0; k < n; ++k)
      for (size_t j = 0; j < n; ++j)
        out.push_back({{at("C", k, j)}, closed ? d.reduce(d.C[k][j]) : ex(0)});
    return out;
  };
  const auto g_outputs = [&] {
    std::vector<Output> out;
    for (size_t k = 0; k < n; ++k) out.push_back({{"g[" + idx(k) + "]"}, d.g[k]});
    return out;
  };
  std::vector<Spec> specs;
  specs.push_back({"mass_matrix", "const double* q, double* M",
                   "M(q), row-major, rotor inertia included", &v_q, M_outputs(), M_recursive,
                   "the composite-rigid-body algorithm"});
  specs.push_back({"coriolis_matrix", "const double* q, const double* qd, double* C",
                   "C(q, qd), row-major, C_kj = sum_i c_ijk qd_i", &v_qd, C_outputs(), C_recursive,
                   "the Coriolis-matrix recursion (Echeandia & Wensing)"});
  specs.push_back({"gravity", "const double* q, double* g", "g(q) = dP/dq", &v_q, g_outputs(),
                   g_recursive, "the composite inertias"});
  {
    Spec s{"inverse_dynamics",
           "const double* q, const double* qd, const double* qdd, double* tau",
           "tau = M qdd + C qd + g + tau_f(qd), friction and rotor inertia included",
           &v_all,
           {}};
    for (size_t k = 0; k < n; ++k)
      s.outputs.push_back({{"tau[" + idx(k) + "]"}, closed ? d.reduce(d.tau[k]) : ex(0)});
    s.recursive = [&](FunctionBuilder& b) { return rnea_tau(b, model, d); };
    s.algorithm = "the recursive Newton-Euler algorithm";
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
          Output o{{"c[" + idx((i * n + j) * n + k) + "]"},
                   closed ? d.christoffel[i][j][k] : ex(0)};
          if (j != i) o.targets.push_back("c[" + idx((j * n + i) * n + k) + "]");
          s.outputs.push_back(o);
        }
    s.recursive = [&](FunctionBuilder& b) {
      const auto c = christoffel_recursive(b, model, d);
      std::vector<int> roots;
      for (size_t i = 0; i < n; ++i)
        for (size_t j = i; j < n; ++j)
          for (size_t k = 0; k < n; ++k) roots.push_back(c[i][j][k]);
      return roots;
    };
    s.algorithm = "the Christoffel recursion (Echeandia & Wensing)";
    specs.push_back(s);
  }
  {
    // M, C and g in one call: one set of sines and cosines, the composite inertias shared
    Spec s{"mass_coriolis_gravity",
           "const double* q, const double* qd, double* M, double* C, double* g",
           "M(q), C(q, qd) and g(q) in one call (as the three functions above), sharing the sines, "
           "cosines and composite inertias",
           &v_qd, M_outputs()};
    for (const auto& part : {C_outputs(), g_outputs()})
      s.outputs.insert(s.outputs.end(), part.begin(), part.end());
    s.recursive = [&](FunctionBuilder& b) {
      std::vector<int> roots = M_recursive(b);
      for (const auto& part : {C_recursive(b), g_recursive(b)})
        roots.insert(roots.end(), part.begin(), part.end());
      return roots;
    };
    s.algorithm = "CRBA, the Coriolis-matrix recursion and the composite inertias";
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
    << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n";
  src << "// " << name << ".cpp: generated by `eldyn codegen` (docs/derive.md); plain C++17.\n"
      << "#include \"" << name << ".h\"\n\n#include <cmath>\n\n"
      << "// With GCC on x86-64 Linux, each function is built three times, for x86-64-v4 "
         "(AVX-512),\n"
      << "// x86-64-v3 (AVX2, FMA) and plain x86-64, and the loader binds the one this CPU "
         "runs\n"
      << "// (target_clones). Compiled for a CPU with AVX2 (-march=native, ...) or with "
         "-DELDYN_CODEGEN_NO_CLONES:\n"
      << "// one build only.\n"
      << "#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && "
         "defined(__GLIBC__) && \\\n"
      << "    !defined(__AVX2__) && !defined(ELDYN_CODEGEN_NO_CLONES)\n"
      << "#define " << name
      << "_CLONES __attribute__((target_clones(\"arch=x86-64-v4\", \"arch=x86-64-v3\", "
         "\"default\")))\n"
      << "#else\n#define " << name << "_CLONES\n#endif\n";
  if (!symbolic) {
    h << "enum { " << name << "_dof = " << n << " };\n\n";
  } else {
    // the parameters: their order, names, meanings and the model's values
    const size_t P = params.size();
    h << "enum { " << name << "_dof = " << n << ", " << name << "_num_parameters = " << P
      << " };\n\n"
      << "// The model's parameters p[0 .. " << P - 1
      << "], the last argument before the outputs of every function\n"
      << "// (the model's zero parameters are not among them: they are 0 in the code):\n";
    src << "\nconst char* const " << name << "_parameter_names[" << name
        << "_num_parameters] = {\n";
    std::ostringstream values;
    for (size_t k = 0; k < P; ++k) {
      const Parameter& par = d.parameters[k];
      char shown[32];
      std::snprintf(shown, sizeof shown, "%.12g", par.value);
      h << "//   p[" << k << "] = " << par.symbol.get_name() << ": " << par.meaning << " (" << shown
        << ")\n";
      src << "    \"" << par.symbol.get_name() << "\",\n";
      values << "    " << literal(par.value) << ",\n";
      code.parameters.push_back(par.symbol.get_name());
    }
    src << "};\nconst double " << name << "_parameter_values[" << name << "_num_parameters] = {\n"
        << values.str() << "};\n";
    h << "/// The names of p[k] (\"m1\", \"a2\", ...) and their values in the model.\n"
      << "extern const char* const " << name << "_parameter_names[" << name << "_num_parameters];\n"
      << "extern const double " << name << "_parameter_values[" << name << "_num_parameters];\n\n";
  }
  if (!closed && source == Source::closed_form)
    throw ArgumentError(
        "codegen: the derivation has no closed-form dynamics (closed_form_dynamics = false)");
  for (const Spec& s : specs) {
    const std::string suffix = s.suffix;
    // M and g always have their closed form; C, tau, c_ijk (and M, C, g together) only with
    // the closed-form dynamics
    const bool has_closed = closed || suffix == "mass_matrix" || suffix == "gravity";
    FunctionBuilder fb(*s.vars);
    OperationCount ops;
    std::string body = has_closed ? fb.emit(s.outputs, ops) : "";
    std::string what = s.what;
    // the recursive algorithm on symbols, when it is asked for or cheaper than the closed form
    GeneratedFunction gf{name + "_" + s.suffix, ops, has_closed ? "closed form" : "", ops, {}};
    if (s.recursive && !mimic) {
      std::string from = "\n// from the closed form";
      if (!has_closed) {
        FunctionBuilder rb(*s.vars);
        body = rb.emit(s.outputs, s.recursive(rb), gf.recursive);
        ops = gf.recursive;
        gf.source = s.algorithm;
        from = std::string("\n// from ") + s.algorithm + " on symbols (the closed form not formed)";
      } else if (source != Source::closed_form) {
        FunctionBuilder rb(*s.vars);
        std::string rbody = rb.emit(s.outputs, s.recursive(rb), gf.recursive);
        const OperationCount& r = gf.recursive;
        from += " (" + std::to_string(ops.adds + ops.muls) + " operations; " + s.algorithm +
                " on symbols: " + std::to_string(r.adds + r.muls) + ")";
        if (source == Source::recursive || r.adds + r.muls < ops.adds + ops.muls) {
          body = std::move(rbody);
          ops = r;
          gf.source = s.algorithm;
          from = std::string("\n// from ") + s.algorithm + " on symbols (the closed form: " +
                 std::to_string(gf.closed_form.adds + gf.closed_form.muls) + " operations)";
        }
      }
      what += from;
    }
    gf.ops = ops;
    const std::string fn = gf.name;
    code.functions.push_back(gf);
    const std::string args = signature(s.args);
    h << "/// " << s.what << "\n"
      << "void " << fn << "(" << args << ");\n";
    src << "\n// " << what << "\n// operations: " << ops.adds << " adds, " << ops.muls << " muls, "
        << ops.trig << " sin/cos, " << ops.temporaries << " temporaries\n"
        << name << "_CLONES void " << fn << "(" << args << ") {\n";
    for (const char* a : {"qdd", "qd", "q", "p"}) {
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
