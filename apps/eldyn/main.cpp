// eldyn: the command-line tool. One subcommand per file (info.cpp, eval.cpp, check.cpp,
// speed.cpp, simulate.cpp, derive.cpp, codegen.cpp; fk and jacobian in frames.cpp); run.cpp
// parses the command line and turns errors into messages.
// Exit codes: 0 success, 1 a check failed, a result is not finite or a simulation stopped at a
// joint limit, 2 bad input or usage. `eldyn` alone prints the usage on stderr, exit code 2.
#include "common.hpp"

int main(int argc, char** argv) {
  return eldyn::cli::run(argc, argv);
}
