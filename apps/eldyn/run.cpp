// The command line parsed and run: every subcommand registered, every exception turned into
// "error: ..." lines on stderr and an exit code (main.cpp calls it; so does the command-line
// fuzz target, fuzz/fuzz_cli.cpp).
#include <CLI/CLI.hpp>
#include <eldyn/eldyn.hpp>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include "common.hpp"
#include "view_command.hpp"

namespace eldyn::cli {
namespace {

// the message on one line: newlines of multi-line messages become "; "
std::string one_line(std::string msg) {
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  for (size_t p; (p = msg.find('\n')) != std::string::npos;) msg.replace(p, 1, "; ");
  return msg;
}

// prints "error: <message>" on stderr and returns the exit code
int fail(const std::string& msg, int code) {
  std::cerr << "error: " << one_line(msg) << "\n";
  return code;
}

// a model's problems, one "error: " line each (a ModelError lists every problem of a file)
int fail_lines(const std::string& msg, int code) {
  std::istringstream lines(msg);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) std::cerr << "error: " << line << "\n";
  return code;
}

// "unknown subcommand 'x' (valid: ...)" when the first word is not a subcommand, else empty
std::string unknown_subcommand(CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  const std::string word = argv[1];
  std::string valid;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->get_name() == word) return "";
    valid += (valid.empty() ? "" : ", ") + sub->get_name();
  }
  return "unknown subcommand '" + word + "' (valid: " + valid + ")";
}

}  // namespace

int run(int argc, char** argv) {
  CLI::App app{
      "eldyn: rigid-body dynamics of robot arms (M, C, g, tau, identity checks, simulation)"};
  app.name("eldyn");
  app.require_subcommand(1);
  int status = 0;
  add_info(app, status);
  add_fk(app, status);
  add_jacobian(app, status);
  add_eval(app, status);
  add_derivatives(app, status);
  add_check(app, status);
  add_speed(app, status);
  add_parameters(app, status);
  add_identify(app, status);
  add_excite(app, status);
  add_task(app, status);
  add_simulate(app, status);
  add_expand(app, status);
  add_view(app, status);
#ifdef ELDYN_HAVE_SYMBOLIC
  add_derive(app, status);
  add_codegen(app, status);
#endif
  // no subcommand: the usage, which lists them, on stderr (nothing was done: exit code 2)
  if (argc < 2) {
    std::cerr << app.help();
    return 2;
  }
  if (const std::string bad = unknown_subcommand(app, argc, argv); !bad.empty())
    return fail(bad, 2);
  try {
    app.parse(argc, argv);
    return status;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(e.what(), 2);
  } catch (const eldyn::ModelError& e) {
    return fail_lines(e.what(), 2);
  } catch (const std::invalid_argument& e) {
    return fail(e.what(), 2);
  } catch (const eldyn::NumericalError& e) {
    return fail(e.what(), 1);
  } catch (const std::exception& e) {
    return fail(e.what(), 2);
  } catch (...) {
    return fail("unknown internal error", 2);
  }
}

}  // namespace eldyn::cli
