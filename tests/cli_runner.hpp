// Running the command-line tool `eldyn` as a process from a test: one scratch directory per test
// process, stdout and stderr captured, the exit code. Shared by every CLI test
// (tests/test_cli*.cpp, tests/symbolic/). ELDYN_CLI is the tool's path ("" when it is not built),
// ELDYN_MODELS_DIR the bundled models.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace eldyn::testing::cli {

namespace fs = std::filesystem;

/// What a run of the tool gave.
struct Outcome {
  int code = -1;  ///< exit code, -1 when killed by a signal
  std::string out, err;
};

/// A scratch directory for this test process, removed at exit.
struct ScratchDir {
  fs::path path = fs::temp_directory_path() / ("eldyn_test_cli_" + std::to_string(getpid()));
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// The scratch directory (one per process).
inline const fs::path& scratch() {
  static const ScratchDir dir;
  return dir.path;
}

/// A path in the scratch directory.
inline std::string scratch_path(const std::string& name) {
  return (scratch() / name).string();
}

/// Writes `text` to a scratch file and returns its path.
inline std::string scratch_file(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

/// The whole file (bytes as they are).
inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// s in single quotes for /bin/sh.
inline std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q.append(c == '\'' ? "'\\''" : std::string(1, c));
  return q.append("'");
}

/// Runs `eldyn args...` with stdout and stderr captured in files and stdin empty.
inline Outcome run(const std::vector<std::string>& args) {
  const fs::path out = scratch() / "stdout", err = scratch() / "stderr";
  std::string cmd = quote(ELDYN_CLI);
  // appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string here
  for (const std::string& a : args) cmd.append(" ").append(quote(a));
  cmd.append(" >").append(quote(out.string())).append(" 2>").append(quote(err.string()));
  cmd.append(" </dev/null");
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// A bundled model's path.
inline std::string model(const std::string& file) {
  return std::string(ELDYN_MODELS_DIR) + "/" + file;
}

/// The number of lines of s.
inline int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/// A fixture that skips its tests when the tool is not built.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(ELDYN_CLI).empty()) GTEST_SKIP() << "eldyn_cli is not built";
  }
};

}  // namespace eldyn::testing::cli
