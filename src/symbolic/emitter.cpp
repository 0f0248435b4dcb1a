// Horner nesting of the derivation's polynomials into the graph, and the C++ emitter of a
// function's graph (emitter.hpp).
#include "emitter.hpp"

#include <cmath>
#include <eldyn/error.hpp>
#include <map>
#include <utility>

namespace eldyn::symbolic {

using GiNaC::ex;

FunctionBuilder::FunctionBuilder(const std::vector<Variable>& vars) : vars_(vars) {
  // one graph variable per variable, and where each symbol stands in the nesting order
  for (size_t i = 0; i < vars_.size(); ++i) {
    var_nodes_.push_back(g_.variable(vars_[i].name));
    position_.emplace(vars_[i].symbol, i);
  }
}

FunctionBuilder::Term FunctionBuilder::term(const ex& t) const {
  // t = coefficient * product of powers of the variables
  Term out{std::vector<unsigned char>(vars_.size(), 0), 1.0};
  const auto factor = [&](const ex& f) {
    if (GiNaC::is_a<GiNaC::numeric>(f)) {
      out.coef *= GiNaC::ex_to<GiNaC::numeric>(f).to_double();
      return;
    }
    // a variable or a positive integer power of one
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
    out.exps[pos->second] = static_cast<unsigned char>(out.exps[pos->second] + k);
  };
  if (GiNaC::is_a<GiNaC::mul>(t))
    for (size_t i = 0; i < t.nops(); ++i) factor(t.op(i));
  else
    factor(t);
  return out;
}

int FunctionBuilder::horner(const ex& e) {
  // e's terms as exponent vectors, nested from the first variable on
  if (e.is_zero()) return g_.constant(0);
  Poly p;
  if (GiNaC::is_a<GiNaC::add>(e))
    for (size_t i = 0; i < e.nops(); ++i) p.push_back(term(e.op(i)));
  else
    p.push_back(term(e));
  return horner(std::move(p), 0);
}

// the terms of p have no variable before `from`
int FunctionBuilder::horner(Poly p, size_t from) {
  // v: the first variable any term has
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
  // p = sum_k a_k v^k, the a_k by degree
  std::map<int, Poly> by_degree;
  for (Term& t : p) {
    const int k = t.exps[v];
    t.exps[v] = 0;
    by_degree[k].push_back(std::move(t));
  }
  // r = a_deg, then r = a_k + v r down to k = 0
  const int deg = by_degree.rbegin()->first;
  int r = horner(std::move(by_degree[deg]), v + 1);
  for (int k = deg - 1; k >= 0; --k) {
    r = g_.mul(var_nodes_[v], r);
    const auto a = by_degree.find(k);
    if (a != by_degree.end()) r = g_.add(horner(std::move(a->second), v + 1), r);
  }
  return r;
}

std::string FunctionBuilder::emit(const std::vector<Output>& outputs, OperationCount& ops) {
  // each output's nested graph (-1 for 0), then the body that stores them
  std::vector<int> roots;
  for (const Output& o : outputs)
    roots.push_back(o.value.is_zero() || o.targets.empty() ? -1 : horner(o.value));
  return emit(outputs, roots, ops);
}

std::set<std::string> FunctionBuilder::count_references(const std::vector<int>& roots) {
  // refs_[id]: the uses of node id (by a root or a parent), each node's children counted once
  refs_.assign(g_.size(), 0);
  std::vector<char> seen(g_.size(), 0);
  std::vector<int> stack;
  for (const int r : roots)
    if (r >= 0) {
      ++refs_[static_cast<size_t>(r)];
      stack.push_back(r);
    }
  std::set<std::string> used;  // the variables the roots need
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
  return used;
}

std::string FunctionBuilder::emit(const std::vector<Output>& outputs, const std::vector<int>& roots,
                                  OperationCount& ops) {
  const std::set<std::string> used = count_references(roots);
  names_.assign(g_.size(), "");
  defined_.assign(g_.size(), 0);
  ops_ = &ops;
  body_.str("");
  // the sines, cosines and Coulomb indicators the function uses
  for (const Variable& v : vars_)
    if (!v.definition.empty() && used.count(v.name)) {
      body_ << "  " << v.definition << "\n";
      if (v.trig) ++ops.trig;
    }
  // each output: its temporaries, then its value, copied into its other targets
  for (size_t i = 0; i < outputs.size(); ++i) {
    const Output& o = outputs[i];
    body_ << o.before;
    ops.adds += o.before_ops.adds;
    ops.muls += o.before_ops.muls;
    if (o.targets.empty()) continue;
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

bool FunctionBuilder::temporary(int id) const {
  // a sum or product used more than once
  const Graph::Node& nd = g_.node(id);
  return (nd.kind == Graph::Add || nd.kind == Graph::Mul) && refs_[static_cast<size_t>(id)] > 1;
}

// defines the temporaries id needs (and id itself if it is one), children first
void FunctionBuilder::define(int id) {
  const Graph::Node& nd = g_.node(id);
  if (nd.kind == Graph::Const || nd.kind == Graph::Var || defined_[static_cast<size_t>(id)]) return;
  defined_[static_cast<size_t>(id)] = 1;
  for (const int c : nd.children) define(c);
  if (temporary(id)) {
    const std::string value = statement(id, true);
    std::string& t = names_[static_cast<size_t>(id)];
    t.assign(1, 't');  // not t = "t": g++ 12 warns falsely there (-Wrestrict, GCC bug 105651)
    t += std::to_string(ops_->temporaries++);
    body_ << "  const double " << names_[static_cast<size_t>(id)] << " = " << value << ";\n";
  }
}

// the expression of id as a whole right-hand side
std::string FunctionBuilder::statement(int id, bool force_render) {
  if (g_.node(id).kind == Graph::Const) return literal(g_.node(id).value);
  const Text t = force_render ? render(id) : ref(id);
  if (!t.negative) return t.text;
  ++ops_->adds;  // the negation
  return t.sum ? "-(" + t.text + ")" : "-" + t.text;
}

// a node where it is used: a variable, a constant, its temporary or its expression
FunctionBuilder::Text FunctionBuilder::ref(int id) {
  const Graph::Node& nd = g_.node(id);
  if (nd.kind == Graph::Var) return {false, nd.name, false};
  if (nd.kind == Graph::Const) return {nd.value < 0, literal(std::abs(nd.value)), false};
  if (!names_[static_cast<size_t>(id)].empty())
    return {false, names_[static_cast<size_t>(id)], false};
  return render(id);
}

FunctionBuilder::Text FunctionBuilder::render(int id) {
  const Graph::Node& nd = g_.node(id);
  return nd.kind == Graph::Mul ? render_product(nd) : render_sum(nd);
}

FunctionBuilder::Text FunctionBuilder::render_product(const Graph::Node& nd) {
  // |coefficient| * factors, the signs of the coefficient and the factors multiplied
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

FunctionBuilder::Text FunctionBuilder::render_sum(const Graph::Node& nd) {
  // the terms and the constant; the positive items first, the constant last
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

}  // namespace eldyn::symbolic
