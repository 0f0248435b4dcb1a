// Shared pieces of the eldyn command-line tool: model options, number parsing, text output.
//
// Every subcommand registers itself with add_<name>(app, status); its callback throws on bad
// input (eldyn::ModelError, std::invalid_argument, CLI::Error) and run() turns the exception
// into one "error: ..." line on stderr and exit code 2. `status` receives the exit code of a
// run that completed (0, or 1 when a check failed or a result is not finite).
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <eldyn/eldyn.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace eldyn::cli {

/// Parses and runs a command line (argv[0] is the program's name): the exit code, every error
/// printed as "error: ..." lines on stderr (run.cpp).
int run(int argc, char** argv);

// --- subcommands (info.cpp, eval.cpp, check.cpp, speed.cpp, simulate.cpp, frames.cpp) ---
void add_info(CLI::App& app, int& status);
void add_fk(CLI::App& app, int& status);        // frames.cpp
void add_jacobian(CLI::App& app, int& status);  // frames.cpp
void add_eval(CLI::App& app, int& status);
void add_derivatives(CLI::App& app, int& status);  // derivatives.cpp
void add_check(CLI::App& app, int& status);
void add_speed(CLI::App& app, int& status);
void add_simulate(CLI::App& app, int& status);
void add_derive(CLI::App& app, int& status);      // derive.cpp, when built with the symbolic engine
void add_codegen(CLI::App& app, int& status);     // codegen.cpp, likewise
void add_parameters(CLI::App& app, int& status);  // identify.cpp
void add_identify(CLI::App& app, int& status);    // identify.cpp
void add_excite(CLI::App& app, int& status);      // excite.cpp
void add_task(CLI::App& app, int& status);        // task.cpp
void add_expand(CLI::App& app, int& status);      // expand.cpp

// A result that cannot be printed (NaN, Inf) is an eldyn::NumericalError: exit code 1, never a
// printed NaN.

/// The model file and the options that shape the model, as given on the command line.
struct ModelOptions {
  std::string path;                     ///< MODEL
  std::string root;                     ///< --root LINK
  std::vector<std::string> tips;        ///< --tip LINK (repeatable)
  std::vector<std::string> locks;       ///< --lock JOINT=VALUE (repeatable)
  std::string gravity;                  ///< --gravity gx,gy,gz (empty: the model's)
  bool allow_nonphysical = false;       ///< --allow-nonphysical
  bool quiet = false;                   ///< --quiet: the model's warnings not printed
  std::vector<std::string> packages;    ///< --package NAME=DIR (repeatable; .xacro files)
  std::vector<std::string> xacro_args;  ///< --xacro-arg NAME=VALUE (repeatable; .xacro files)
};

/// Registers MODEL, --root, --tip, --lock, --gravity, --allow-nonphysical, --quiet, --package
/// and --xacro-arg on `sub`.
void add_model_options(CLI::App& sub, ModelOptions& opts);

/// Registers --package NAME=DIR and --xacro-arg NAME=VALUE (both repeatable) on `sub`.
void add_xacro_options(CLI::App& sub, std::vector<std::string>& packages,
                       std::vector<std::string>& args);

/// The xacro options of --package and --xacro-arg entries, in the command line's vocabulary.
/// Throws std::invalid_argument "--package: 'x' is not NAME=DIR", "--package NAME=DIR: no such
/// directory", "--xacro-arg: 'x' is not NAME=VALUE", "... NAME given twice".
XacroOptions parse_xacro_options(const std::vector<std::string>& packages,
                                 const std::vector<std::string>& args);

/// Registers --method METHOD (recursive or lagrange; an unknown one names both) on `sub`.
void add_method_option(CLI::App& sub, std::string& method, const std::string& help);

/// Registers --factorization F (christoffel or alternative; an unknown one names both) on `sub`.
void add_factorization_option(CLI::App& sub, std::string& factorization, const std::string& help);

/// The method and the factorization of `sub`, checked together: the alternative factorization
/// is on the textbook path only, so it makes `method` "lagrange" when --method was not given and
/// is an error with --method recursive (std::invalid_argument naming both options).
lagrange::Factorization resolve_factorization(const CLI::App& sub, std::string& method,
                                              const std::string& factorization);

/// Registers --no-friction on `sub` (eval, check, simulate: wherever tau is computed).
void add_no_friction_option(CLI::App& sub, bool& no_friction);

/// The model with every joint's friction removed, tau_f = 0 (Model::with_bodies).
Model without_friction(const Model& model);

/// The index of the frame `name`; else an error naming the model file, the frame and some frames
/// that exist (a few names and the tips).
int frame_named(const Model& model, const std::string& path, const std::string& name,
                const std::string& option = "--frame");

/// True when some joint of the model has friction (tau_f is not always 0).
bool has_friction(const Model& model);

/// Loads the model the options describe; prints each model warning once to stderr as
/// "warning: ..." (not with --quiet, nor when print_warnings is false: info lists them in its
/// report). Throws ModelError / std::invalid_argument on bad input.
Model load(const ModelOptions& opts, bool print_warnings = true);

/// Parses one number, the whole text ("1e-3", "-0.5"); throws std::invalid_argument
/// "<arg>: '<text>' is not a number" or "<arg>: value <pos> is not finite".
double parse_number(const std::string& arg, const std::string& text, int pos = 0);

/// Parses a comma-separated list of exactly `expected` finite numbers; an empty `text` of an
/// omitted option gives zeros when `omitted` is true. Throws std::invalid_argument naming `arg`.
Eigen::VectorXd parse_vector(const std::string& arg, const std::string& text, int expected,
                             bool omitted = false);

/// Parses a per-joint vector: one number (given to every joint) or a comma-separated list of
/// exactly n; throws std::invalid_argument "<arg>: expected 1 or <n> values, got <k>" otherwise.
Eigen::VectorXd parse_joint_vector(const std::string& arg, const std::string& text, int n);

/// Parses --lock JOINT=VALUE entries into a joint -> value map.
std::map<std::string, double> parse_locks(const std::vector<std::string>& locks);

/// A number in `digits` significant digits ("inf", "-inf" for infinities).
std::string fmt(double x, int digits = 10);

/// Throws NumericalError "<what> is not finite" unless every entry of m is finite.
void require_finite(const std::string& what, const Eigen::Ref<const Eigen::MatrixXd>& m);

/// A text table with left-aligned (text) or right-aligned (number) columns.
class Table {
 public:
  explicit Table(std::vector<std::string> header, std::vector<bool> right_aligned = {});
  void add_row(std::vector<std::string> row);
  /// The table, columns separated by two spaces, each line indented by `indent`.
  std::string str(const std::string& indent = "  ") const;

 private:
  std::vector<std::vector<std::string>> rows_;
  std::vector<bool> right_;
};

/// A matrix (or a vector as one column) with joint names as row labels, 10 digits; a header
/// line of column labels when `column_labels` is not empty.
/// A vector as a JSON list; a matrix as a JSON list of its rows.
nlohmann::ordered_json json_list(const Eigen::VectorXd& v);
nlohmann::ordered_json json_rows(const Eigen::MatrixXd& m);

std::string format_matrix(const Eigen::Ref<const Eigen::MatrixXd>& m,
                          const std::vector<std::string>& row_labels,
                          const std::vector<std::string>& column_labels = {});

/// "[0]", "[1]", ... "[n-1]": column labels of an n x n joint-space matrix.
std::vector<std::string> index_labels(int n);

}  // namespace eldyn::cli
