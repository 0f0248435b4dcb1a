// libFuzzer target: the command line's option and vector parsing, through eldyn::cli::run
// (apps/eldyn/run.cpp) as the tool runs it. The input's first byte picks a subcommand and a
// bundled model; each following line is one argument after MODEL. A bad argument must give
// "error: ..." and an exit code; a crash, a sanitizer report, an escaping exception or a hang is
// a finding. Subcommands that write files (derive, codegen) or run for as long as they are told
// (simulate, speed) are left out; check is fuzzed with its default number of samples.
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <streambuf>
#include <string>
#include <vector>

#include "common.hpp"  // apps/eldyn

namespace {

// discards everything: the subcommands' output is not what is fuzzed
struct NullBuffer : std::streambuf {
  int overflow(int c) override { return c; }
};

const char* const kSubcommands[] = {"eval", "info", "fk", "jacobian", "check"};
const char* const kModels[] = {"two_link.urdf", "puma560.yaml", "panda.urdf", "stanford.yaml"};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static NullBuffer null;
  std::cout.rdbuf(&null);
  std::cerr.rdbuf(&null);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* bytes, size_t size) {
  if (size == 0 || size > 4096) return 0;
  const unsigned pick = bytes[0];
  const std::string command = kSubcommands[pick % 5];
  const std::string model = std::string(ELDYN_MODELS_DIR) + "/" + kModels[(pick / 5) % 4];
  std::vector<std::string> args{"eldyn", command, model};
  const std::string rest(reinterpret_cast<const char*>(bytes) + 1, size - 1);
  for (size_t begin = 0; begin <= rest.size() && args.size() < 24;) {
    const size_t end = std::min(rest.find('\n', begin), rest.size());
    args.push_back(rest.substr(begin, end - begin));
    begin = end + 1;
  }
  // check's work grows with its samples: fuzzed with the default number only
  if (command == "check")
    for (const std::string& a : args)
      if (a.find("sampl") != std::string::npos) return 0;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  eldyn::cli::run(static_cast<int>(args.size()), argv.data());
  return 0;
}
