// The hash-consed expression graph of a generated function (graph.hpp).
#include "graph.hpp"

#include <algorithm>
#include <cstdio>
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
