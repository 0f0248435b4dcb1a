// The canonical form of the derivation's expressions (include/eldyn/symbolic/derivation.hpp):
// expanded polynomials in s_i, c_i, the prismatic q_i and the velocities, every s_i^2 replaced
// by 1 - c_i^2, so that two expressions are equal exactly when their difference expands to 0;
// derivatives by the chain rule in that form; and the textbook presentation (joint sums s12,
// c23, ... and collected terms) the report prints.
#include <algorithm>
#include <eldyn/symbolic/derivation.hpp>

namespace eldyn::symbolic {

using GiNaC::ex;

size_t Derivation::terms(const ex& e) {
  // a sum's operands, else one term (none for 0)
  if (e.is_zero()) return 0;
  return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1;
}

namespace {

// r (expanded) with s^k = s^(k mod 2) (1 - c^2)^(k div 2)
ex reduce_joint(const ex& r, const GiNaC::symbol& s, const GiNaC::symbol& c) {
  // the coefficients of s^0 .. s^deg, the powers from s^2 on replaced
  const int deg = r.degree(s);
  if (deg < 2) return r;
  const ex one_minus_c2 = 1 - GiNaC::pow(c, 2);
  ex out = r.coeff(s, 0) + r.coeff(s, 1) * s;
  for (int k = 2; k <= deg; ++k)
    out += r.coeff(s, k) * GiNaC::pow(s, k % 2) * GiNaC::pow(one_minus_c2, k / 2);
  return out.expand();
}

}  // namespace

size_t Derivation::size(const ex& e) {
  // a sum: its operands' sizes added; a product: multiplied; else 1
  if (e.is_zero()) return 0;
  if (GiNaC::is_a<GiNaC::add>(e)) {
    size_t n = 0;
    for (size_t i = 0; i < e.nops(); ++i) n += size(e.op(i));
    return n;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    size_t n = 1;
    for (size_t i = 0; i < e.nops(); ++i) n *= std::max<size_t>(1, size(e.op(i)));
    return n;
  }
  return 1;
}

ex Derivation::reduce(const ex& e) const {
  // expanded, then s_i^2 = 1 - c_i^2 joint by joint
  ex r = e.expand();
  for (int i = 0; i < n; ++i)
    if (types[static_cast<size_t>(i)] == JointType::revolute)
      r = reduce_joint(r, s[static_cast<size_t>(i)], c[static_cast<size_t>(i)]);
  return r;
}

ex Derivation::diff_q(const ex& e, int k) const {
  // a prismatic q_k is a variable of the polynomial
  const size_t u = static_cast<size_t>(k);
  if (types[u] == JointType::prismatic) return e.diff(q[u]).expand();
  // d/dq f(s, c) = df/ds c - df/dc s: of e's sines only s_k can reach degree 2
  return reduce_joint((e.diff(s[u]) * c[u] - e.diff(c[u]) * s[u]).expand(), s[u], c[u]);
}

ex Derivation::canonical(const ex& e) const {
  if (sums.empty()) return reduce(e);
  // a joint sum in terms of the joints' own sines and cosines, the shorter sums first
  GiNaC::exmap m;
  for (const AngleSum& a : sums) {
    // sin and cos of q_first + ... + q_j, joint by joint by the addition theorems
    ex sa = s[static_cast<size_t>(a.first)], ca = c[static_cast<size_t>(a.first)];
    for (int j = a.first + 1; j <= a.last; ++j) {
      const ex sj = s[static_cast<size_t>(j)], cj = c[static_cast<size_t>(j)];
      const ex sn = (sa * cj + ca * sj).expand(), cn = (ca * cj - sa * sj).expand();
      sa = sn;
      ca = cn;
    }
    m[a.s] = sa;
    m[a.c] = ca;
  }
  return reduce(e.subs(m));
}

namespace {

// e with the joint sums substituted where that shortens it: c_a c_k -> c_{a+k} + s_a s_k,
// s_a c_k -> s_{a+k} - c_a s_k, the shorter sums first
ex with_joint_sums(const Derivation& d, ex e) {
  for (const AngleSum& a : d.sums) {
    // the sum a.first..a.last - 1 (a joint or a shorter sum) and the last joint
    ex sp = d.s[static_cast<size_t>(a.first)], cp = d.c[static_cast<size_t>(a.first)];
    for (const AngleSum& b : d.sums)
      if (b.first == a.first && b.last == a.last - 1) sp = b.s, cp = b.c;
    const ex sk = d.s[static_cast<size_t>(a.last)], ck = d.c[static_cast<size_t>(a.last)];
    GiNaC::lst rules;
    rules.append(cp * ck == a.c + sp * sk);
    rules.append(sp * ck == a.s - cp * sk);
    const ex t = e.subs(rules, GiNaC::subs_options::algebraic).expand();
    if (Derivation::terms(t) <= Derivation::terms(e)) e = t;
  }
  return e;
}

// the sines and cosines: of the revolute joints, then of the joint sums
GiNaC::lst trig_symbols(const Derivation& d) {
  GiNaC::lst trig;
  for (int i = 0; i < d.n; ++i)
    if (d.types[static_cast<size_t>(i)] == JointType::revolute) {
      trig.append(d.c[static_cast<size_t>(i)]);
      trig.append(d.s[static_cast<size_t>(i)]);
    }
  for (const AngleSum& a : d.sums) {
    trig.append(a.c);
    trig.append(a.s);
  }
  return trig;
}

// a collected term = coefficient * trig monomial, the coefficient factored when it is a small
// sum
ex factored(const ex& term, const GiNaC::lst& trig) {
  ex coeff = 1, mono = 1;
  const ex factors = GiNaC::is_a<GiNaC::mul>(term) ? term : GiNaC::lst{term};
  for (size_t f = 0; f < factors.nops(); ++f) {
    const ex x = factors.op(f);
    bool is_trig = false;
    for (size_t k = 0; k < trig.nops() && !is_trig; ++k)
      is_trig =
          x.is_equal(trig.op(k)) || (GiNaC::is_a<GiNaC::power>(x) && x.op(0).is_equal(trig.op(k)));
    (is_trig ? mono : coeff) *= x;
  }
  if (!GiNaC::is_a<GiNaC::numeric>(coeff) && !GiNaC::is_a<GiNaC::symbol>(coeff) &&
      Derivation::terms(coeff.expand()) > 1 && Derivation::terms(coeff.expand()) <= 12)
    coeff = GiNaC::factor(coeff.expand());
  return coeff * mono;
}

}  // namespace

ex Derivation::pretty(const ex& e0) const {
  const ex e = with_joint_sums(*this, reduce(e0));
  // collect over the sines and cosines; factor the small coefficients
  const GiNaC::lst trig = trig_symbols(*this);
  if (trig.nops() == 0 || terms(e) < 2) return e;
  const ex collected = GiNaC::collect(e, trig, true);
  if (!GiNaC::is_a<GiNaC::add>(collected)) return collected;
  ex out = 0;
  for (size_t t = 0; t < collected.nops(); ++t) out += factored(collected.op(t), trig);
  return out;
}

}  // namespace eldyn::symbolic
