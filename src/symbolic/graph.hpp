// The expression graph of one generated function (src/symbolic/codegen.cpp): constants,
// variables, sums and products of nodes, hash-consed by structure so that a subexpression
// built twice is one node. Its arithmetic folds constants and drops zeros as nodes are built;
// the recursions on symbols (recursions.cpp, spatial.hpp) run on it as on a scalar type.
#pragma once

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace eldyn::symbolic {

/// A double literal that reads back to the same double: 17 significant digits ("1.0", not "1").
std::string literal(double x);

/// One function's expression graph; nodes are ints (their index), the scalar type of the
/// recursions on symbols.
class Graph {
 public:
  enum Kind { Const, Var, Add, Mul };
  struct Node {
    Kind kind;
    double value = 0;  ///< Const: the value; Add: the constant term; Mul: the coefficient
    std::string name;  ///< Var
    std::vector<int> children;
  };
  using Scalar = int;

  int constant(double v) { return intern({Const, v, "", {}}); }
  int zero() { return constant(0); }
  int variable(const std::string& name) { return intern({Var, 0, name, {}}); }

  /// a + b as one sum node (the nesting of Horner's scheme; constants folded into its term)
  int add(int a, int b);
  /// v r, v a variable (the nesting of Horner's scheme; a negative coefficient kept outside)
  int mul(int v, int r);
  /// c x
  int scale(int x, double c);
  /// a b, constants folded
  int product(int a, int b);
  /// a + b, constants folded, c x + d x = (c + d) x
  int sum(int a, int b);
  /// a - b
  int difference(int a, int b) { return sum(a, scale(b, -1)); }
  /// the canonical form of x: the graph's nodes are canonical as built (spatial.hpp's Ring)
  int fold(int x) const { return x; }

  /// The nodes the roots depend on (the roots among them), children before parents.
  std::vector<int> closure(const std::vector<int>& roots) const;
  /// Forward-mode differentiation: the derivative of each root along one direction, given by
  /// `seed` (a variable node and its derivative node; every other variable's is 0), over
  /// `order` = closure(roots). The results are nodes of this graph, hash-consed like the rest.
  std::vector<int> derivative(const std::vector<int>& order, const std::vector<int>& roots,
                              const std::vector<std::pair<int, int>>& seed);
  /// The roots with the variable nodes of `values` replaced by their nodes (`order` =
  /// closure(roots)); constants folded and zeros dropped again.
  std::vector<int> substitute(const std::vector<int>& order, const std::vector<int>& roots,
                              const std::vector<std::pair<int, int>>& values);

  /// The roots with their sums collected: a sum used once inside another is merged into it
  /// and like terms are combined (c x + ... + d x = (c + d) x, zeros dropped), so that what
  /// cancels across a sum's nesting is not emitted. The results are nodes of this graph.
  std::vector<int> collect(const std::vector<int>& roots);

  const Node& node(int i) const { return nodes_[static_cast<size_t>(i)]; }
  size_t size() const { return nodes_.size(); }

 private:
  int intern(const Node& n);
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> table_;
};

}  // namespace eldyn::symbolic
