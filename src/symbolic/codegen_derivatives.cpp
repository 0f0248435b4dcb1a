// `eldyn codegen --derivatives` (include/eldyn/symbolic/codegen.hpp): the derivatives of the
// inverse and forward dynamics, from either of two sources, whichever gives fewer operations
// (as for every function):
// - the derivative recursion on symbols (recursions.hpp, rnea_derivatives_recursive: the
//   equations of include/eldyn/recursive/derivatives.hpp in body axes, on the quantities of the
//   Coriolis recursion), or
// - tau's closed form differentiated on the function's graph in forward mode
//   (Graph::derivative), one direction per coordinate: q_j through s_j and c_j (ds_j = c_j dq_j,
//   dc_j = -s_j dq_j) or itself (prismatic), qd_j itself; the only one for mimic joints.
// Hash-consing shares the common subexpressions and drops the zeros; the sums are collected
// (Graph::collect). The forward dynamics' function adds M (the composite-rigid-body algorithm
// or its closed form) and b = tau(q, qd, 0), factors M = L D L^T and solves for qdd as
// straight-line code, then forms M^-1 and the products -M^-1 dtau/dq, -M^-1 dtau/dqd on the
// graph (the zeros of dtau skipped).
#include <cstddef>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "codegen_steps.hpp"
#include "recursions.hpp"

namespace eldyn::symbolic {

using GiNaC::ex;

namespace {

constexpr const char* kInverseArgs =
    "const double* q, const double* qd, const double* qdd, double* dtau_dq, double* dtau_dqd";
constexpr const char* kForwardArgs =
    "const double* q, const double* qd, const double* tau, double* dqdd_dq, double* dqdd_dqd, "
    "double* Minv";
constexpr const char* kAlgorithm = "the derivative recursion";

std::string element(const char* a, size_t k) {
  return std::string(a) + "[" + std::to_string(k) + "]";
}

// The nodes of tau's derivatives, dtau_i/dq_j (row-major, i n + j) then dtau_i/dqd_j.
std::vector<int> tau_derivatives(FunctionBuilder& fb, const Derivation& d,
                                 const std::vector<int>& tau) {
  Graph& g = fb.graph();
  const size_t n = static_cast<size_t>(d.n);
  const std::vector<int> order = g.closure(tau);
  std::vector<int> out(2 * n * n);
  for (size_t j = 0; j < n; ++j) {
    // the directions: q_j through its sine and cosine (or itself), qd_j
    std::vector<std::pair<int, int>> dq;
    if (d.types[j] == JointType::revolute) {
      const int s = fb.horner(d.s[j]), c = fb.horner(d.c[j]);
      dq = {{s, c}, {c, g.scale(s, -1)}};
    } else {
      dq = {{fb.horner(d.q[j]), g.constant(1)}};
    }
    const std::vector<int> a = g.derivative(order, tau, dq);
    const std::vector<int> b = g.derivative(order, tau, {{fb.horner(d.qd[j]), g.constant(1)}});
    for (size_t i = 0; i < n; ++i) {
      out[i * n + j] = a[i];
      out[n * n + i * n + j] = b[i];
    }
  }
  return out;
}

// tau's nodes from its closed form (friction included)
std::vector<int> closed_tau(FunctionBuilder& fb, const Derivation& d) {
  std::vector<int> tau;
  for (const ex& t : d.tau) tau.push_back(fb.horner(d.reduce(t)));
  return tau;
}

using Terms = std::vector<std::pair<std::string, std::string>>;

// "a0*b0 + a1*b1 + ...", its operations counted
std::string products(const Terms& terms, OperationCount& ops) {
  std::string s;
  for (const auto& [a, b] : terms) {
    if (!s.empty()) s += " + ";
    s += a;
    s += '*';
    s += b;
  }
  ops.muls += terms.size();
  ops.adds += terms.size() - 1;
  return s;
}

// the strings one after another
std::string cat(std::initializer_list<std::string> parts) {
  std::string s;
  for (const std::string& p : parts) s += p;
  return s;
}

// head, or (head - (a0*b0 + a1*b1 + ...)) where there are terms; its operations counted
std::string less(const std::string& head, const Terms& t, OperationCount& ops) {
  if (t.empty()) return head;
  ++ops.adds;
  return cat({"(", head, " - (", products(t, ops), "))"});
}

// The straight-line code of M = L D L^T (L unit lower triangular in L[i n + j], i > j; r_j =
// 1 / D_jj; E_ij = L_ij D_jj; M's lower triangle in M[i n + j]) and of qdd = M^-1 (tau - b) by
// the two triangular solves: no square roots; a division counted as a multiplication.
std::string factor_and_solve(size_t n, OperationCount& ops) {
  const auto at = [n](const char* a, size_t i, size_t j) { return element(a, i * n + j); };
  std::string s = "  // M = L D L^T (r_j = 1 / D_jj, E_ij = L_ij D_jj), qdd = M^-1 (tau - b)\n";
  for (size_t j = 0; j < n; ++j) {
    // r_j, then column j below the diagonal
    Terms t;
    for (size_t k = 0; k < j; ++k) t.push_back({at("E", j, k), at("L", j, k)});
    s += cat({"  r[", std::to_string(j), "] = 1.0 / ", less(at("M", j, j), t, ops), ";\n"});
    ++ops.muls;
    for (size_t i = j + 1; i < n; ++i) {
      Terms u;
      for (size_t k = 0; k < j; ++k) u.push_back({at("E", i, k), at("L", j, k)});
      s += cat({"  ", at("E", i, j), " = ", less(at("M", i, j), u, ops), ";\n  ", at("L", i, j),
                " = ", at("E", i, j), "*r[", std::to_string(j), "];\n"});
      ++ops.muls;
    }
  }
  // L y = tau - b (y in qdd), then L^T qdd = D^-1 y
  for (size_t i = 0; i < n; ++i) {
    Terms t;
    for (size_t k = 0; k < i; ++k) t.push_back({at("L", i, k), element("qdd", k)});
    const std::string k = std::to_string(i);
    s += cat({"  qdd[", k, "] = ", less(cat({"tau[", k, "] - b[", k, "]"}), t, ops), ";\n"});
    ++ops.adds;
  }
  for (size_t i = n; i-- > 0;) {
    Terms t;
    for (size_t k = i + 1; k < n; ++k) t.push_back({at("L", k, i), element("qdd", k)});
    const std::string k = std::to_string(i);
    s += cat({"  qdd[", k, "] = ", less(cat({"qdd[", k, "]*r[", k, "]"}), t, ops), ";\n"});
    ++ops.muls;
  }
  return s;
}

// M^-1 = W^T D^-1 W with W = L^-1 (unit lower triangular: W_ij = -sum_{j <= k < i} L_ik W_kj),
// as nodes over the variables L[i n + j] and r[i]: Minv[i][j].
std::vector<std::vector<int>> inverse_nodes(Graph& g, size_t n) {
  const auto var = [&](const char* a, size_t k) { return g.variable(element(a, k)); };
  std::vector<std::vector<int>> W(n, std::vector<int>(n, g.zero())), Mi = W;
  for (size_t j = 0; j < n; ++j) {
    W[j][j] = g.constant(1);
    for (size_t i = j + 1; i < n; ++i) {
      int s = g.zero();
      for (size_t k = j; k < i; ++k) s = g.sum(s, g.product(var("L", i * n + k), W[k][j]));
      W[i][j] = g.scale(s, -1);
    }
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) {
      int s = g.zero();
      for (size_t k = j; k < n; ++k)
        s = g.sum(s, g.product(g.product(W[k][i], var("r", k)), W[k][j]));
      Mi[i][j] = Mi[j][i] = s;
    }
  return Mi;
}

// tau at qdd = 0 (b = C qd + g + tau_f) from tau's nodes
std::vector<int> bias(FunctionBuilder& fb, const Derivation& d, const std::vector<int>& tau) {
  Graph& g = fb.graph();
  std::vector<std::pair<int, int>> rest;
  for (const GiNaC::symbol& a : d.qdd) rest.push_back({fb.horner(a), g.zero()});
  return g.substitute(g.closure(tau), tau, rest);
}

// the nodes of the derivative recursion, dtau/dq then dtau/dqd, row-major, and (`tau`) tau
std::vector<int> recursive_derivatives(FunctionBuilder& fb, const Model& model, const Derivation& d,
                                       std::vector<int>* tau = nullptr) {
  const TauDerivatives D = rnea_derivatives_recursive(fb, model, d);
  std::vector<int> out;
  for (const NodeMatrix* X : {&D.dq, &D.dqd})
    for (const std::vector<int>& row : *X) out.insert(out.end(), row.begin(), row.end());
  if (tau) *tau = D.tau;
  return out;
}

// The order in which the recursion makes the entries of dtau/dq and dtau/dqd (k = m n^2 + i n
// + j, m = 0 for dtau_i/dq_j, 1 for dtau_i/dqd_j), emitted so that the values of one chain
// are used while they are fresh: for each body j, leaves to root, its pairs with itself and
// each ancestor i (row j, column j); then the entries of no pair (0 on a branching tree).
std::vector<size_t> entry_order(const Model& model) {
  const size_t n = static_cast<size_t>(model.n());
  std::vector<size_t> order;
  std::vector<char> placed(2 * n * n, 0);
  const auto place = [&](size_t r, size_t c) {
    for (size_t m = 0; m < 2; ++m) {
      const size_t k = m * n * n + r * n + c;
      if (!placed[k]) order.push_back(k);
      placed[k] = 1;
    }
  };
  for (size_t j = n; j-- > 0;)
    for (int i = static_cast<int>(j); i >= 0; i = model.parent(i)) {
      place(j, static_cast<size_t>(i));
      place(static_cast<size_t>(i), j);
    }
  for (size_t k = 0; k < 2 * n * n; ++k)
    if (!placed[k]) order.push_back(k);
  return order;
}

// the roots in `order`
std::vector<int> ordered(const std::vector<int>& roots, const std::vector<size_t>& order) {
  std::vector<int> out;
  for (const size_t k : order) out.push_back(roots[k]);
  return out;
}

// The forward dynamics' nodes from M, b = tau(q, qd, 0) and D = dtau/dq, dtau/dqd (at the
// qdd the code solves for): M's lower triangle and b (into the local arrays M, b), M^-1's
// upper triangle (Minv), D in `order` (into the local array D), then -M^-1 dtau/dq and -M^-1
// dtau/dqd (row-major) over D's entries, its zeros skipped.
std::vector<int> forward_roots(Graph& g, const NodeMatrix& M, const std::vector<int>& b,
                               const std::vector<int>& dtau, const std::vector<size_t>& order) {
  const size_t n = M.size();
  // M's lower triangle, b and D in order, their sums collected together
  std::vector<int> roots;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) roots.push_back(M[i][j]);
  roots.insert(roots.end(), b.begin(), b.end());
  const size_t head = roots.size();
  const std::vector<int> Do = ordered(dtau, order);
  roots.insert(roots.end(), Do.begin(), Do.end());
  roots = g.collect(roots);
  std::vector<int> D(dtau.size());
  for (size_t t = 0; t < order.size(); ++t) D[order[t]] = roots[head + t];
  // then M^-1 and D
  const std::vector<std::vector<int>> Mi = inverse_nodes(g, n);
  std::vector<int> Minv;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) Minv.push_back(Mi[i][j]);
  roots.insert(roots.begin() + static_cast<std::ptrdiff_t>(head), Minv.begin(), Minv.end());
  // -M^-1 D for D = dtau/dq, dtau/dqd
  for (size_t m = 0; m < 2; ++m)
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        int s = g.zero();
        for (size_t k = 0; k < n; ++k) {
          const size_t e = m * n * n + k * n + j;
          if (g.node(D[e]).kind != Graph::Const || g.node(D[e]).value != 0)
            s = g.sum(s, g.product(Mi[i][k], g.variable(element("dtau", e))));
        }
        roots.push_back(g.scale(s, -1));
      }
  return roots;
}

// The outputs of forward_roots: the local arrays first (declared before them), the L D L^T
// factors and qdd before M^-1.
std::vector<Output> forward_outputs(size_t n, const std::vector<size_t>& order) {
  const std::string nn = std::to_string(n * n), n1 = std::to_string(n);
  std::vector<Output> out;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j <= i; ++j) out.push_back({{element("M", i * n + j)}, ex(0)});
  out[0].before = cat({"  double M[", nn, "], ", n > 1 ? cat({"L[", nn, "], E[", nn, "], "}) : "",
                       "b[", n1, "], r[", n1, "], qdd[", n1, "], dtau[", std::to_string(2 * n * n),
                       "];\n  // M (lower triangle) and b = tau(q, qd, 0)\n"});
  for (size_t i = 0; i < n; ++i) out.push_back({{element("b", i)}, ex(0)});
  const size_t first = out.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) {
      Output o{{element("Minv", i * n + j)}, ex(0)};
      if (j != i) o.targets.push_back(element("Minv", j * n + i));
      out.push_back(o);
    }
  out[first].before = factor_and_solve(n, out[first].before_ops) + "  // M^-1 = L^-T D^-1 L^-1\n";
  for (const size_t k : order) out.push_back({{element("dtau", k)}, ex(0)});
  out[first + n * (n + 1) / 2].before =
      "  // dtau = dtau/dq, dtau/dqd at qdd; -M^-1 dtau/dq, -M^-1 dtau/dqd\n";
  for (const char* a : {"dqdd_dq", "dqdd_dqd"})
    for (size_t k = 0; k < n * n; ++k) out.push_back({{element(a, k)}, ex(0)});
  return out;
}

}  // namespace

std::vector<Spec> derivative_functions(const Model& model, const Derivation& d,
                                       const Variables& vars) {
  const size_t n = static_cast<size_t>(d.n);
  const Model* m = &model;
  const Derivation* dp = &d;
  const std::vector<size_t> order = entry_order(model);
  std::vector<Spec> specs;
  // dtau/dq, dtau/dqd, in the recursion's order
  std::vector<Output> inverse;
  for (const size_t k : order)
    inverse.push_back({{element(k < n * n ? "dtau_dq" : "dtau_dqd", k % (n * n))}, ex(0)});
  Spec inv{"inverse_dynamics_derivatives", kInverseArgs,
           "dtau/dq and dtau/dqd of tau(q, qd, qdd) of the inverse dynamics above, n x n "
           "row-major (dtau_dq[i n + j] = dtau_i/dq_j):\n// friction and rotor inertia as "
           "there, the viscous b_i on dtau_dqd's diagonal, the Coulomb term's derivative 0 "
           "(exact for qd_i != 0)",
           &vars.all, inverse};
  inv.recursive = [m, dp, order](FunctionBuilder& b) {
    return b.graph().collect(ordered(recursive_derivatives(b, *m, *dp), order));
  };
  inv.closed = [dp, order](FunctionBuilder& b) {
    return b.graph().collect(ordered(tau_derivatives(b, *dp, closed_tau(b, *dp)), order));
  };
  inv.algorithm = kAlgorithm;
  specs.push_back(inv);
  // dqdd/dq, dqdd/dqd, M^-1
  Spec fwd{"forward_dynamics_derivatives", kForwardArgs,
           "qdd = M^-1 (tau - b(q, qd)) and its derivatives, n x n row-major: dqdd_dq = -M^-1 "
           "dtau/dq and dqdd_dqd = -M^-1 dtau/dqd\n// (dtau as above, at that qdd) and Minv = "
           "M^-1 = dqdd/dtau; from M = L D L^T (M positive definite, as a physical model's is)",
           &vars.all, forward_outputs(n, order)};
  fwd.recursive = [m, dp, order](FunctionBuilder& b) {
    // M shares the composites and F2's chain; b = tau(q, qd, 0) the recursion's spatial forces
    const NodeMatrix M = crba_mass_matrix(b, *m, *dp);
    std::vector<int> tau;
    const std::vector<int> D = recursive_derivatives(b, *m, *dp, &tau);
    return forward_roots(b.graph(), M, bias(b, *dp, tau), D, order);
  };
  fwd.closed = [dp, order](FunctionBuilder& b) {
    NodeMatrix M(dp->M.size());
    for (size_t i = 0; i < M.size(); ++i)
      for (const ex& e : dp->M[i]) M[i].push_back(b.horner(e));
    const std::vector<int> tau = closed_tau(b, *dp);
    return forward_roots(b.graph(), M, bias(b, *dp, tau), tau_derivatives(b, *dp, tau), order);
  };
  fwd.algorithm = "CRBA, the derivative recursion and M = L D L^T,";
  specs.push_back(fwd);
  return specs;
}

}  // namespace eldyn::symbolic
