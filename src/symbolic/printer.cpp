// The report's printer of numbers and expressions (printer.hpp) and symbolic::to_latex.
#include "printer.hpp"

#include <algorithm>
#include <cstdio>
#include <eldyn/symbolic/report.hpp>
#include <sstream>
#include <tuple>
#include <utility>

namespace eldyn::symbolic {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

std::string str(const numeric& x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// x with 12 significant digits
std::string twelve_digits(const numeric& x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", x.to_double());
  return buf;
}

}  // namespace

std::string latex_number(const numeric& x0) {
  const numeric x = GiNaC::abs(x0);
  if (x.is_integer()) return str(x);
  // the denominator without its factors 2 and 5: 1 when the decimal expansion is finite
  numeric q = x.denom();
  int twos = 0, fives = 0;
  while (GiNaC::irem(q, 2).is_zero()) q = GiNaC::iquo(q, 2), ++twos;
  while (GiNaC::irem(q, 5).is_zero()) q = GiNaC::iquo(q, 5), ++fives;
  const std::string p = str(x.numer()), den = str(x.denom());
  if (q != 1) {
    if (p.size() <= 6 && den.size() <= 6) return "\\frac{" + p + "}{" + den + "}";
    return twelve_digits(x);
  }
  // x = digits 10^-k: its significant digits and the decimal exponent of the leading one
  const int k = std::max(twos, fives);
  std::string digits = str(x * numeric(10).power(k));
  std::string sig = digits;
  while (sig.size() > 1 && sig.back() == '0') sig.pop_back();
  const int lead = static_cast<int>(digits.size()) - 1 - k;  // x = d.ddd 10^lead
  if (sig.size() > 15) return twelve_digits(x);
  if (lead < -4) {
    std::string m = sig.substr(0, 1);
    if (sig.size() > 1) {
      m += '.';
      m += sig.substr(1);
    }
    return m + " \\cdot 10^{" + std::to_string(lead) + "}";
  }
  // the decimal point k digits from the right, trailing zeros dropped
  if (static_cast<int>(digits.size()) <= k)
    digits.insert(0, static_cast<size_t>(k) + 1 - digits.size(), '0');
  std::string s = digits.substr(0, digits.size() - static_cast<size_t>(k)) + "." +
                  digits.substr(digits.size() - static_cast<size_t>(k));
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

Printer::Printer(const Derivation& d) {
  // parameters: masses, offsets, centres of mass, inertias, rotor inertias, friction, gravity
  int index = 0;
  for (const Parameter& p : d.parameters) {
    const std::string name = p.symbol.get_name();
    const auto starts = [&](const char* s) { return name.rfind(s, 0) == 0; };
    const int kind = starts("m")                                   ? 0
                     : starts("p") || starts("a") || starts("d")   ? 1
                     : starts("rc")                                ? 2
                     : starts("Ir")                                ? 4
                     : starts("I")                                 ? 3
                     : starts("b") || starts("fc") || starts("fo") ? 5
                                                                   : 6;
    rank_[p.symbol] = kTrig / 10 * kind + index++;
  }
  // the coordinates: prismatic q, then c, s, then velocities, accelerations, Coulomb symbols
  for (int i = 0; i < d.n; ++i) {
    const size_t u = static_cast<size_t>(i);
    rank_[d.q[u]] = kTrig - 1000 + i;
    rank_[d.c[u]] = kTrig + 2 * i;
    rank_[d.s[u]] = kTrig + 2 * i + 1;
    rank_[d.qd[u]] = kVelocity + i;
    rank_[d.qdd[u]] = kVelocity + 1000 + i;
    rank_[d.coulomb[u].sign] = kVelocity + 2000 + 3 * i;
    rank_[d.coulomb[u].positive] = kVelocity + 2001 + 3 * i;
    rank_[d.coulomb[u].negative] = kVelocity + 2002 + 3 * i;
  }
  // the joint sums after the joints' sines and cosines
  index = 0;
  for (const AngleSum& a : d.sums) {
    rank_[a.c] = kTrig + 1000 + 2 * index;
    rank_[a.s] = kTrig + 1001 + 2 * index++;
  }
}

std::vector<std::string> Printer::terms(const ex& e) const {
  if (e.is_zero()) return {"0"};
  std::vector<ex> ts;
  if (GiNaC::is_a<GiNaC::add>(e))
    for (size_t i = 0; i < e.nops(); ++i) ts.push_back(e.op(i));
  else
    ts.push_back(e);
  // each term printed with its sign, then sorted by its key
  std::vector<std::pair<Key, std::pair<bool, std::string>>> keyed;
  for (const ex& t : ts) {
    bool negative = false;
    const std::string body = term(t, negative);
    keyed.push_back({trig_key(t), {negative, body}});
  }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  for (size_t i = 0; i < keyed.size(); ++i) {
    const bool neg = keyed[i].second.first;
    out.push_back((i == 0 ? (neg ? "-" : "") : (neg ? "- " : "+ ")) + keyed[i].second.second);
  }
  return out;
}

std::string Printer::operator()(const ex& e) const {
  std::string s;
  for (const std::string& t : terms(e)) s += (s.empty() ? "" : " ") + t;
  return s;
}

bool Printer::Key::operator<(const Key& o) const {
  return std::tie(degree, trig, rest) < std::tie(o.degree, o.trig, o.rest);
}

int Printer::rank(const ex& f) const {
  if (GiNaC::is_a<GiNaC::symbol>(f)) {
    const auto it = rank_.find(f);
    return it == rank_.end() ? 0 : it->second;
  }
  if (GiNaC::is_a<GiNaC::power>(f)) return rank(f.op(0));
  int r = 1 << 30;  // a sum: where its first symbol goes
  for (GiNaC::const_preorder_iterator it = f.preorder_begin(); it != f.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) r = std::min(r, rank(*it));
  return r == (1 << 30) ? 0 : r;
}

bool Printer::is_trig(const ex& f) const {
  // a sine or cosine (of a joint or a sum) or a power of one
  const int r = rank(f);
  return r >= kTrig && r < kVelocity && !GiNaC::is_a<GiNaC::add>(f);
}

Printer::Key Printer::trig_key(const ex& t) const {
  // each factor's rank, as often as its power, into the sines and cosines or the rest
  Key key;
  for (const ex& f : factors(t)) {
    if (GiNaC::is_a<numeric>(f)) continue;
    const int times = GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(1))
                          ? std::max(1, GiNaC::ex_to<numeric>(f.op(1)).to_int())
                          : 1;
    for (int k = 0; k < times; ++k) (is_trig(f) ? key.trig : key.rest).push_back(rank(f));
  }
  key.degree = static_cast<int>(key.trig.size());
  std::sort(key.trig.begin(), key.trig.end());
  std::sort(key.rest.begin(), key.rest.end());
  return key;
}

std::vector<ex> Printer::factors(const ex& t) {
  std::vector<ex> fs;
  if (GiNaC::is_a<GiNaC::mul>(t))
    for (size_t i = 0; i < t.nops(); ++i) fs.push_back(t.op(i));
  else
    fs.push_back(t);
  return fs;
}

std::string Printer::factor(const ex& f, bool& negative) const {
  // a number, a symbol, a power of a symbol or of a sum, a sum in parentheses, else GiNaC's
  if (GiNaC::is_a<numeric>(f)) {
    negative = GiNaC::ex_to<numeric>(f).is_negative();
    return latex_number(GiNaC::ex_to<numeric>(f));
  }
  if (GiNaC::is_a<GiNaC::symbol>(f)) return GiNaC::ex_to<GiNaC::symbol>(f).get_TeX_name();
  if (GiNaC::is_a<GiNaC::power>(f)) {
    bool n = false;
    const ex base = f.op(0);
    const std::string b =
        GiNaC::is_a<GiNaC::symbol>(base) ? factor(base, n) : "\\left(" + (*this)(base) + "\\right)";
    return b + "^{" + (*this)(f.op(1)) + "}";
  }
  if (GiNaC::is_a<GiNaC::add>(f)) return "\\left(" + (*this)(f) + "\\right)";
  std::ostringstream os;
  os << GiNaC::latex << f;
  return os.str();
}

// |t| printed, its sign in `negative`
std::string Printer::term(const ex& t, bool& negative) const {
  // the numeric coefficient, then the other factors by rank
  std::vector<ex> fs = factors(t);
  numeric coeff = 1;
  std::vector<ex> rest;
  for (const ex& f : fs)
    if (GiNaC::is_a<numeric>(f))
      coeff *= GiNaC::ex_to<numeric>(f);
    else
      rest.push_back(f);
  std::stable_sort(rest.begin(), rest.end(),
                   [this](const ex& a, const ex& b) { return rank(a) < rank(b); });
  negative = coeff.is_negative();
  std::string s;
  if (rest.empty() || GiNaC::abs(coeff) != 1) s = latex_number(coeff);
  for (const ex& f : rest) {
    bool n = false;
    if (!s.empty()) s += ' ';
    s += factor(f, n);
  }
  return s;
}

std::string to_latex(const GiNaC::ex& e, const Derivation& d) {
  return Printer(d)(e);
}

}  // namespace eldyn::symbolic
