// The printer of the report's expressions (src/symbolic/report.cpp, symbolic::to_latex): LaTeX
// with the factors of a product in the textbook's order and the terms of a sum by their
// sines and cosines.
#pragma once

#include <ginac/ginac.h>

#include <eldyn/symbolic/derivation.hpp>
#include <map>
#include <string>
#include <vector>

namespace eldyn::symbolic {

/// |x| as LaTeX: a short decimal when its expansion is finite (2^a 5^b denominators) and has at
/// most 15 significant digits (x 10^k below 10^-4), else a short fraction or 12 digits.
std::string latex_number(const GiNaC::numeric& x);

/// Prints expressions with the factors of a product in the textbook's order: number,
/// parameters, prismatic coordinates, sines and cosines, velocities, accelerations, friction
/// indicators; sums of terms with the lowest powers of the sines and cosines first.
class Printer {
 public:
  explicit Printer(const Derivation& d);

  /// The signed terms of e: "2.54", "+ 1.2 c_{2}", "- 0.6 s_{2}"; {"0"} for zero.
  std::vector<std::string> terms(const GiNaC::ex& e) const;
  /// e on one line.
  std::string operator()(const GiNaC::ex& e) const;

 private:
  static constexpr int kTrig = 100000, kVelocity = 200000;  // where the ranks of symbols start

  // the order of terms: by their degree in the sines and cosines, then by which ones (joint
  // order, sums after the joints), then by their other factors
  struct Key {
    int degree = 0;
    std::vector<int> trig, rest;
    bool operator<(const Key& o) const;
  };

  int rank(const GiNaC::ex& f) const;
  bool is_trig(const GiNaC::ex& f) const;
  Key trig_key(const GiNaC::ex& t) const;
  static std::vector<GiNaC::ex> factors(const GiNaC::ex& t);
  std::string factor(const GiNaC::ex& f, bool& negative) const;
  std::string term(const GiNaC::ex& t, bool& negative) const;

  std::map<GiNaC::ex, int, GiNaC::ex_is_less> rank_;  // where each symbol goes in a product
};

}  // namespace eldyn::symbolic
