// `eldyn task`, run as a process: the JSON keys, the matrices equal to the library's at the
// state given (row-major), the rows and reference options, the first tip as the default frame,
// a loader option reaching the model (--gravity), and one-line refusals: a singular task
// without --damping (exit 1, naming the option), an unknown frame, bad rows, a negative damping.
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "expect.hpp"
#include "json_matrices.hpp"

namespace {

using namespace eldyn::testing::cli;
const auto matrix = eldyn::testing::json_matrix;
const auto vector = eldyn::testing::json_vector;

class TaskCli : public CliTest {};

TEST_F(TaskCli, PrintsTheLibrarysTaskSpace) {
  const std::string file = model("panda.urdf");
  const eldyn::Model panda = eldyn::load_model(file);
  const Eigen::VectorXd q{{0.1, -0.4, 0.2, -1.8, 0.3, 1.2, 0.5}};
  const Eigen::VectorXd qd{{0.5, -0.2, 0.3, 0.1, -0.6, 0.4, 0.2}};
  eldyn::Data data(panda);
  for (const char* rows : {"all", "position", "orientation"})
    for (const char* ref : {"local-world-aligned", "local"}) {
      const Outcome r = run(
          {"task", file, "--frame", "panda_link8", "--q", "0.1,-0.4,0.2,-1.8,0.3,1.2,0.5", "--qd",
           "0.5,-0.2,0.3,0.1,-0.6,0.4,0.2", "--rows", rows, "--reference", ref, "--json"});
      ASSERT_EQ(r.code, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      eldyn::TaskFrame task{panda.frame_index("panda_link8"), eldyn::task_rows_from_string(rows),
                            std::string(ref) == "local"
                                ? eldyn::ReferenceFrame::local
                                : eldyn::ReferenceFrame::local_world_aligned,
                            0};
      eldyn::task_space_dynamics(panda, data, q, qd, task);
      const std::string at = std::string("rows ") + rows + ", " + ref;
      using eldyn::testing::agree;
      EXPECT_TRUE(agree(at, "Lambda", matrix(j["Lambda"]), data.Lambda, data.Lambda.norm(), 1e-12));
      EXPECT_TRUE(agree(at, "mu", matrix(j["mu"]), data.mu, data.mu.norm(), 1e-12));
      EXPECT_TRUE(agree(at, "gravity", vector(j["gravity"]), data.task_gravity,
                        data.task_gravity.norm(), 1e-12));
      EXPECT_TRUE(agree(at, "Jbar", matrix(j["Jbar"]), data.Jbar, data.Jbar.norm(), 1e-12));
      EXPECT_NEAR(j["smallest_singular_value"].get<double>(), data.smallest_singular_value,
                  1e-12 * data.smallest_singular_value);
      EXPECT_EQ(j["rows"].size(), static_cast<size_t>(eldyn::task_dimension(task.rows)));
    }
}

TEST_F(TaskCli, DefaultsAndLoaderOptions) {
  // the first tip frame; --gravity 0,0,0 leaves no task gravity
  const std::string file = model("ur5.urdf");
  const Outcome r =
      run({"task", file, "--q", "0.1,-1,1.2,0.3,0.4,0.5", "--gravity", "0,0,0", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frame"], "ee_link");
  EXPECT_EQ(vector(j["gravity"]).norm(), 0.0);
  EXPECT_EQ(matrix(j["mu"]).norm(), 0.0);  // qd = 0
  // the text report names the frame and the quantities
  const Outcome t = run({"task", file, "--q", "0.1,-1,1.2,0.3,0.4,0.5"});
  ASSERT_EQ(t.code, 0) << t.err;
  for (const char* word : {"ee_link", "Lambda", "mu", "Jbar", "smallest singular value"})
    EXPECT_NE(t.out.find(word), std::string::npos) << word;
}

TEST_F(TaskCli, RefusesInOneLine) {
  const std::string file = model("ur5.urdf");
  // q = 0 is a singularity of the UR5: exit 1, the option to use named; damped: fine
  Outcome r = run({"task", file});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("singular"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--damping"), std::string::npos) << r.err;
  EXPECT_EQ(run({"task", file, "--damping", "0.05"}).code, 0);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"task", file, "--frame", "nope"},
        std::vector<std::string>{"task", file, "--rows", "rotation"},
        std::vector<std::string>{"task", file, "--damping", "-1"},
        std::vector<std::string>{"task", file, "--frame", "world"}}) {
    r = run(args);
    EXPECT_EQ(r.code, 2) << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
