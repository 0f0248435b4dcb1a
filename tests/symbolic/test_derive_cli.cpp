// `eldyn derive`, run as a process: the two-link report has the closed form's entries, the
// LaTeX document is complete, --out writes the file, bad input is one line and exit code 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

using namespace eldyn::testing::cli;

namespace fs = std::filesystem;

using Derive = CliTest;

TEST_F(Derive, TwoLinkMarkdownHasTheClosedForm) {
  const Outcome r = run({"derive", model("two_link.urdf")});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (const char* want :
       {"M_{11} &= 2.54 + 1.2 c_{2}", "M_{12} &= 0.34 + 0.6 c_{2}", "M_{22} &= 0.34",
        "&= 24.525 c_{1} + 5.886 c_{12}", "c_{112} &= 0.6 s_{2}", "c_{121} = c_{211} &= -0.6 s_{2}",
        "C_{12} &= -0.6 s_{2} \\left(\\dot{q}_{1} + \\dot{q}_{2}\\right)", "C_{22} &= 0",
        "is skew-symmetric", "## 1. Generalized coordinates", "## 10. Check"})
    EXPECT_NE(r.out.find(want), std::string::npos) << want << "\n" << r.out;
}

TEST_F(Derive, SymbolicParametersNameTheParameters) {
  const Outcome r = run({"derive", model("puma560.yaml"), "--symbolic-params"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* want : {"$m_{2} = 17.4$", "$a_{2} = 0.4318$", "$d_{3} = 0.15005$", "g_{0}"})
    EXPECT_NE(r.out.find(want), std::string::npos) << want;
}

TEST_F(Derive, LatexIsAStandaloneDocumentAndOutWritesTheFile) {
  const std::string file = (scratch() / "puma.tex").string();
  const Outcome r = run({"derive", model("puma560.yaml"), "--format", "latex", "--out", file});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const std::string tex = slurp(file);
  EXPECT_EQ(tex.rfind("\\documentclass", 0), 0u);
  EXPECT_NE(tex.find("\\end{document}"), std::string::npos);
  EXPECT_NE(tex.find("c_{23}"), std::string::npos);
  // balanced braces
  EXPECT_EQ(std::count(tex.begin(), tex.end(), '{'), std::count(tex.begin(), tex.end(), '}'));
}

// the LaTeX reports of the two-link arm and the PUMA 560 (and the Stanford arm's with symbolic
// parameters) compile with pdflatex
// (scripts/install-deps installs it; skipped where it is missing)
TEST_F(Derive, LatexReportsCompileWithPdflatex) {
  if (std::system("command -v pdflatex >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "pdflatex is not installed (scripts/install-deps installs it)";
  for (const char* file : {"two_link.urdf", "puma560.yaml", "stanford.yaml"}) {
    const bool symbols = std::string(file) == "stanford.yaml";  // and symbolic parameters
    const fs::path dir = scratch() / (std::string("tex_") + file);
    fs::create_directories(dir);
    const std::string tex = (dir / "report.tex").string();
    std::vector<std::string> args{"derive", model(file), "--format", "latex", "--out", tex};
    if (symbols) args.push_back("--symbolic-params");
    const Outcome r = run(args);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string cmd = "cd " + quote(dir.string()) +
                            " && pdflatex -interaction=nonstopmode -halt-on-error report.tex "
                            ">pdflatex.log 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << file << ":\n" << slurp(dir / "pdflatex.log");
    EXPECT_TRUE(fs::exists(dir / "report.pdf")) << file;
  }
}

TEST_F(Derive, BadInputIsOneLineAndExitCodeTwo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"derive", "no/such/model.urdf"},
        std::vector<std::string>{"derive", model("two_link.urdf"), "--format", "html"},
        std::vector<std::string>{"derive", model("two_link.urdf"), "--out", "/no/such/dir/x.md"},
        std::vector<std::string>{"derive", model("two_link.urdf"), "--max-terms", "0"}}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 2) << args.back();
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

}  // namespace
