// Numeric values of a derivation's expressions at one state (include/eldyn/symbolic/
// derivation.hpp): every symbol's value, then the expression evaluated term by term.
#include <cmath>
#include <eldyn/error.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <string>

namespace eldyn::symbolic {

using GiNaC::ex;
using GiNaC::numeric;
using GiNaC::symbol;

Evaluator::Evaluator(const Derivation& d, const std::vector<double>& q,
                     const std::vector<double>& qd, const std::vector<double>& qdd,
                     const std::vector<double>& parameters) {
  // n values of each state vector, one per parameter
  const size_t n = static_cast<size_t>(d.n);
  if (q.size() != n || (!qd.empty() && qd.size() != n) || (!qdd.empty() && qdd.size() != n))
    throw ArgumentError("symbolic::Evaluator: expected " + std::to_string(n) + " values");
  if (!parameters.empty() && parameters.size() != d.parameters.size())
    throw ArgumentError("symbolic::Evaluator: expected " + std::to_string(d.parameters.size()) +
                        " parameter values, got " + std::to_string(parameters.size()));
  // per joint: sin, cos, q, qd, qdd and the Coulomb sign and indicators of qd
  for (size_t i = 0; i < n; ++i) {
    values_[d.s[i]] = std::sin(q[i]);
    values_[d.c[i]] = std::cos(q[i]);
    values_[d.q[i]] = q[i];
    const double v = qd.empty() ? 0.0 : qd[i];
    values_[d.qd[i]] = v;
    values_[d.qdd[i]] = qdd.empty() ? 0.0 : qdd[i];
    values_[d.coulomb[i].sign] = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
    values_[d.coulomb[i].positive] = v > 0 ? 1.0 : 0.0;
    values_[d.coulomb[i].negative] = v < 0 ? 1.0 : 0.0;
  }
  // the joint sums, then the parameters (the model's values unless given)
  for (const AngleSum& a : d.sums) {
    double x = 0;
    for (int j = a.first; j <= a.last; ++j) x += q[static_cast<size_t>(j)];
    values_[a.s] = std::sin(x);
    values_[a.c] = std::cos(x);
  }
  for (size_t k = 0; k < d.parameters.size(); ++k)
    values_[d.parameters[k].symbol] = parameters.empty() ? d.parameters[k].value : parameters[k];
}

double Evaluator::operator()(const ex& e) const {
  // a number, a symbol's value, or sums, products and powers evaluated recursively
  if (GiNaC::is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e).to_double();
  if (GiNaC::is_a<symbol>(e)) {
    const auto it = values_.find(e);
    if (it == values_.end())
      throw ArgumentError("symbolic::Evaluator: no value for " +
                          GiNaC::ex_to<symbol>(e).get_name());
    return it->second;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    double x = 0;
    for (size_t i = 0; i < e.nops(); ++i) x += (*this)(e.op(i));
    return x;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double x = 1;
    for (size_t i = 0; i < e.nops(); ++i) x *= (*this)(e.op(i));
    return x;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    // an integer power by repeated multiplication (as the numeric path's products), else pow
    const ex ex_ = e.op(1);
    const double b = (*this)(e.op(0));
    if (GiNaC::is_a<numeric>(ex_) && GiNaC::ex_to<numeric>(ex_).is_integer()) {
      long k = GiNaC::ex_to<numeric>(ex_).to_long();
      double r = 1;
      const bool inv = k < 0;
      for (k = inv ? -k : k; k > 0; --k) r *= b;
      return inv ? 1 / r : r;
    }
    return std::pow(b, (*this)(ex_));
  }
  throw ArgumentError("symbolic::Evaluator: cannot evaluate this expression");
}

}  // namespace eldyn::symbolic
