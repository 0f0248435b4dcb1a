// From the derivation's expressions to the body of a generated C++ function
// (src/symbolic/codegen.cpp): each output nested Horner-like over the function's variables
// into one hash-consed graph (graph.hpp), the nodes used more than once emitted as
// temporaries `const double tK` in dependency order, and the operations counted as emitted.
#pragma once

#include <ginac/ginac.h>

#include <eldyn/symbolic/codegen.hpp>
#include <set>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "graph.hpp"

namespace eldyn::symbolic {

/// A variable of the expressions: its GiNaC symbol, its name in the code and, for a sine or
/// cosine, the statement that computes it.
struct Variable {
  GiNaC::symbol symbol;
  std::string name;
  std::string definition;  ///< "" for q[i], qd[i], qdd[i]
  bool trig = false;
};

/// An output entry: the array element(s) it is stored in and its expression; `before`, lines
/// of code written before it (and before the temporaries it needs), of `before_ops`
/// operations. An output without targets is only its lines.
struct Output {
  std::vector<std::string> targets;  ///< the first computed, the others copied from it
  GiNaC::ex value;
  std::string before = {};
  OperationCount before_ops = {};
};

/// One generated function: its graph over `vars` (outermost first) and its emitter.
class FunctionBuilder {
 public:
  explicit FunctionBuilder(const std::vector<Variable>& vars);

  /// The graph of e (a polynomial in the variables), nested over the variables in order:
  /// e = a_0 + v (a_1 + v (...)) with v the first variable e has and the a_k nested likewise.
  /// Throws ArgumentError when e is not a polynomial in them.
  int horner(const GiNaC::ex& e);

  /// The body storing the outputs' expressions (nested by horner()) into their targets; adds
  /// its operations to `ops`.
  std::string emit(const std::vector<Output>& outputs, OperationCount& ops);
  /// The body storing the graph nodes `roots` (-1: 0), one per output, into the outputs'
  /// targets; adds its operations to `ops`.
  std::string emit(const std::vector<Output>& outputs, const std::vector<int>& roots,
                   OperationCount& ops);

  Graph& graph() { return g_; }

 private:
  // a polynomial: terms of a coefficient and the exponents of the variables
  struct Term {
    std::vector<unsigned char> exps;
    double coef = 1;
  };
  using Poly = std::vector<Term>;
  // an emitted (sub)expression: its text and sign
  struct Text {
    bool negative = false;  // the value is -text
    std::string text;
    bool sum = false;  // text is a sum: parenthesize it in a product or after a minus
  };

  Term term(const GiNaC::ex& t) const;
  int horner(Poly p, size_t from);
  std::set<std::string> count_references(const std::vector<int>& roots);
  bool temporary(int id) const;
  void define(int id);
  std::string statement(int id, bool force_render = false);
  Text ref(int id);
  Text render(int id);
  Text render_product(const Graph::Node& nd);
  Text render_sum(const Graph::Node& nd);

  const std::vector<Variable>& vars_;
  Graph g_;
  std::vector<int> var_nodes_;
  std::unordered_map<GiNaC::ex, size_t, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> position_;
  std::vector<int> refs_;           // per node: its uses in the roots' graph
  std::vector<std::string> names_;  // per node: its temporary's name, if it is one
  std::vector<char> defined_;       // per node: its temporaries are emitted
  OperationCount* ops_ = nullptr;
  std::ostringstream body_;
};

}  // namespace eldyn::symbolic
