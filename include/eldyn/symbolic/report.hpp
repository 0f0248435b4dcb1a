// The lecture's derivation of a robot's equations of motion, written out for that robot
// (`eldyn derive`, docs/derive.md): Markdown with LaTeX math that renders on GitHub, or a
// standalone LaTeX document.
#pragma once

#include <cstddef>
#include <eldyn/export.hpp>
#include <eldyn/model.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <string>

namespace eldyn::symbolic {

enum class ReportFormat { markdown, latex };

struct ReportOptions {
  ReportFormat format = ReportFormat::markdown;
  /// Entries with more terms (expanded) are not printed, only their size; 0: print every one.
  std::size_t max_terms = 40;
  /// What printed the report, for the note on entries left out ("eldyn derive MODEL --full").
  std::string full_command = "eldyn derive --full";
};

/// The whole report for `model` and its derivation `d` (derive(model, ...)).
ELDYN_API std::string report(const Model& model, const Derivation& d, const ReportOptions& options);

/// An expression as LaTeX math (its pretty() form is the caller's choice): terms with the
/// lowest powers of sines and cosines first, numbers as short decimals when their decimal
/// expansion is finite and short (2.54, 0.0003, 1.2 \cdot 10^{-5}), else as fractions.
ELDYN_API std::string to_latex(const GiNaC::ex& e, const Derivation& d);

}  // namespace eldyn::symbolic
