// The hash-consed expression graph of a generated function (graph.hpp).
#include "graph.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <utility>

namespace eldyn::symbolic {

std::string literal(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s(buf);
  // an integral value still reads as a double
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

int Graph::add(int a, int b) {
  // the constants of a and b into the sum's constant term, the rest its terms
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

int Graph::mul(int v, int r) {
  const Node R = nodes_[static_cast<size_t>(r)];
  // v c: a coefficient of v
  if (R.kind == Const) {
    if (R.value == 0) return constant(0);
    return R.value == 1 ? v : intern({Mul, R.value, "", {v}});
  }
  // v (c x) = c (v x)
  if (R.kind == Mul && R.children.size() == 1)
    return intern({Mul, R.value, "", {v, R.children[0]}});
  if (R.kind == Mul && R.value < 0) {  // the sign outside, where a sum can subtract it
    const int inner = intern({Mul, -R.value, "", R.children});
    return intern({Mul, -1, "", {v, inner}});
  }
  return intern({Mul, 1, "", {v, r}});
}

int Graph::scale(int x, double c) {
  const Node X = nodes_[static_cast<size_t>(x)];
  // 0 x, c 0, 1 x and c k fold
  if (c == 0 || (X.kind == Const && X.value == 0)) return constant(0);
  if (c == 1) return x;
  if (X.kind == Const) return constant(c * X.value);
  // c (d y) = (c d) y
  if (X.kind == Mul && X.children.size() == 1) {
    if (c * X.value == 1) return X.children[0];
    return intern({Mul, c * X.value, "", X.children});
  }
  return intern({Mul, c, "", {x}});
}

int Graph::product(int a, int b) {
  const Node& A = nodes_[static_cast<size_t>(a)];
  const Node& B = nodes_[static_cast<size_t>(b)];
  // a constant factor is a coefficient; two others in the order of their nodes
  if (A.kind == Const) return scale(b, A.value);
  if (B.kind == Const) return scale(a, B.value);
  return intern({Mul, 1, "", {std::min(a, b), std::max(a, b)}});
}

int Graph::sum(int a, int b) {
  // c x + d x = (c + d) x
  const auto split = [&](int x) {
    const Node& X = node(x);
    return X.kind == Mul && X.children.size() == 1 ? std::pair<double, int>{X.value, X.children[0]}
                                                   : std::pair<double, int>{1.0, x};
  };
  const auto [ca, xa] = split(a);
  const auto [cb, xb] = split(b);
  if (xa == xb && node(xa).kind != Const) return scale(xa, ca + cb);
  // 0 + b, a + 0, constants
  if (node(a).kind == Const && node(a).value == 0) return b;
  if (node(b).kind == Const && node(b).value == 0) return a;
  if (node(a).kind == Const && node(b).kind == Const)
    return constant(node(a).value + node(b).value);
  return add(std::min(a, b), std::max(a, b));
}

std::vector<int> Graph::closure(const std::vector<int>& roots) const {
  // depth first from the roots, then in the order of the nodes (a child is older than its
  // parents)
  std::vector<char> seen(nodes_.size(), 0);
  std::vector<int> stack, out;
  for (const int r : roots)
    if (r >= 0) stack.push_back(r);
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    if (seen[static_cast<size_t>(id)]) continue;
    seen[static_cast<size_t>(id)] = 1;
    out.push_back(id);
    for (const int c : node(id).children) stack.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> Graph::derivative(const std::vector<int>& order, const std::vector<int>& roots,
                                   const std::vector<std::pair<int, int>>& seed) {
  // D[x]: dx, children before parents; a constant's and an unseeded variable's are 0
  const int z = zero();
  std::vector<int> D(nodes_.size(), z);
  for (const auto& [v, dv] : seed) D[static_cast<size_t>(v)] = dv;
  for (const int id : order) {
    const Node nd = node(id);  // a copy: the nodes grow
    if (nd.kind == Add) {
      // d(k + sum x) = sum dx
      int s = z;
      for (const int c : nd.children) s = sum(s, D[static_cast<size_t>(c)]);
      D[static_cast<size_t>(id)] = s;
    } else if (nd.kind == Mul) {
      // d(k prod x) = k sum_i dx_i prod_{j != i} x_j
      int s = z;
      for (size_t i = 0; i < nd.children.size(); ++i) {
        int t = D[static_cast<size_t>(nd.children[i])];
        if (t == z) continue;
        for (size_t j = 0; j < nd.children.size(); ++j)
          if (j != i) t = product(t, nd.children[j]);
        s = sum(s, t);
      }
      D[static_cast<size_t>(id)] = scale(s, nd.value);
    }
  }
  std::vector<int> out;
  for (const int r : roots) out.push_back(r < 0 ? z : D[static_cast<size_t>(r)]);
  return out;
}

std::vector<int> Graph::substitute(const std::vector<int>& order, const std::vector<int>& roots,
                                   const std::vector<std::pair<int, int>>& values) {
  // S[x]: x rebuilt from its children's, children before parents
  std::vector<int> S(nodes_.size());
  for (size_t i = 0; i < S.size(); ++i) S[i] = static_cast<int>(i);
  for (const auto& [v, x] : values) S[static_cast<size_t>(v)] = x;
  for (const int id : order) {
    const Node nd = node(id);  // a copy: the nodes grow
    if (nd.kind != Add && nd.kind != Mul) continue;
    // unchanged children: the node itself
    bool same = true;
    for (const int c : nd.children) same = same && S[static_cast<size_t>(c)] == c;
    if (same) continue;
    int r = nd.kind == Add ? constant(nd.value) : constant(1);
    for (const int c : nd.children)
      r = nd.kind == Add ? sum(r, S[static_cast<size_t>(c)])
                         : product(r, S[static_cast<size_t>(c)]);
    S[static_cast<size_t>(id)] = nd.kind == Add ? r : scale(r, nd.value);
  }
  std::vector<int> out;
  for (const int r : roots) out.push_back(r < 0 ? -1 : S[static_cast<size_t>(r)]);
  return out;
}

namespace {

// collect()'s rebuilding, children before parents: each node's new node; each sum's constant
// and terms (node: coefficient), each product's coefficient and factors, for the sums and
// products they are merged into when used only there.
struct Collector {
  Graph& g;
  std::vector<int> uses, S;
  std::map<int, std::pair<double, std::map<int, double>>> sums;
  std::map<int, std::pair<double, std::vector<int>>> products;

  bool once(int c) const { return uses[static_cast<size_t>(c)] == 1; }

  // the coefficient and the factors in the order of their nodes: one node for each product of
  // the same factors
  void product(int id, const Graph::Node& nd) {
    std::pair<double, std::vector<int>> P{nd.value, {}};
    for (const int c : nd.children) {
      const auto merged = products.find(c);
      const int x = S[static_cast<size_t>(c)];
      const Graph::Node& X = g.node(x);
      if (merged != products.end() && once(c)) {
        P.first *= merged->second.first;
        P.second.insert(P.second.end(), merged->second.second.begin(), merged->second.second.end());
      } else if (X.kind == Graph::Const) {
        P.first *= X.value;
      } else if (X.kind == Graph::Mul && X.children.size() == 1 && once(c)) {
        P.first *= X.value;
        P.second.push_back(X.children[0]);
      } else {
        P.second.push_back(x);
      }
    }
    std::sort(P.second.begin(), P.second.end());
    int r = g.constant(1);
    for (const int f : P.second) r = g.product(r, f);
    S[static_cast<size_t>(id)] = g.scale(r, P.first);
    products.emplace(id, std::move(P));
  }

  // the constant and the terms by node, like terms combined, zeros dropped
  void sum(int id, const Graph::Node& nd) {
    std::pair<double, std::map<int, double>> L{nd.value, {}};
    for (const int c : nd.children) {
      const auto merged = sums.find(c);
      const int x = S[static_cast<size_t>(c)];
      const Graph::Node& X = g.node(x);
      if (merged != sums.end() && once(c)) {
        L.first += merged->second.first;
        for (const auto& [y, k] : merged->second.second) L.second[y] += k;
      } else if (X.kind == Graph::Const) {
        L.first += X.value;
      } else if (X.kind == Graph::Mul && X.children.size() == 1) {
        L.second[X.children[0]] += X.value;
      } else {
        L.second[x] += 1;
      }
    }
    int r = g.constant(L.first);
    for (const auto& [y, k] : L.second)
      if (k != 0) r = g.sum(r, g.scale(y, k));
    S[static_cast<size_t>(id)] = r;
    sums.emplace(id, std::move(L));
  }
};

}  // namespace

std::vector<int> Graph::collect(const std::vector<int>& roots) {
  // the uses of each node among the roots' nodes, then each node rebuilt
  const std::vector<int> order = closure(roots);
  Collector c{
      *this, std::vector<int>(nodes_.size(), 0), std::vector<int>(nodes_.size(), -1), {}, {}};
  for (const int r : roots)
    if (r >= 0) ++c.uses[static_cast<size_t>(r)];
  for (const int id : order)
    for (const int x : node(id).children) ++c.uses[static_cast<size_t>(x)];
  for (const int id : order) {
    const Node nd = node(id);  // a copy: the nodes grow
    if (nd.kind == Mul)
      c.product(id, nd);
    else if (nd.kind == Add)
      c.sum(id, nd);
    else
      c.S[static_cast<size_t>(id)] = id;
  }
  std::vector<int> out;
  for (const int r : roots) out.push_back(r < 0 ? -1 : c.S[static_cast<size_t>(r)]);
  return out;
}

int Graph::intern(const Node& n) {
  // the key: the kind, then the name or the value (exact, in hex) and the children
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
  // an existing node of that key, else a new one
  const auto it = table_.find(key);
  if (it != table_.end()) return it->second;
  nodes_.push_back(n);
  const int id = static_cast<int>(nodes_.size()) - 1;
  table_.emplace(std::move(key), id);
  return id;
}

}  // namespace eldyn::symbolic
