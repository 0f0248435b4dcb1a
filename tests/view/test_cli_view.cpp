// `eldyn view` and `simulate --view`, run as a process: the page's data against the library
// (every pose the page shows is eldyn's forward kinematics; the run's q the CSV's, exactly),
// its geometry (meshes embedded, a DH table's links, MJCF geoms), and each error in one line
// with exit code 2. The page in a browser: viewer/test/browser.mjs (Playwright).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <eldyn/eldyn.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

using namespace eldyn::testing::cli;
using Json = nlohmann::json;

const std::string kUr5Meshes = std::string(ELDYN_TEST_DATA_DIR) +
                               "/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf";

// skips a test when this build has no viewer (no Node.js at build time): `eldyn view` says so
class CliView : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    if (IsSkipped()) return;
    const Outcome r = run({"view", model("two_link.urdf"), "--out", scratch_path("probe.html")});
    if (r.code == 2 && r.err.find("built without the viewer") != std::string::npos)
      GTEST_SKIP() << r.err;
  }
};

// the bytes of a base64 text
std::string unbase64(const std::string& s) {
  static const std::string digits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    v = (v << 6) | static_cast<unsigned>(digits.find(c)), bits += 6;
    if (bits >= 8) bits -= 8, out += static_cast<char>((v >> bits) & 0xff);
  }
  return out;
}

// a base64 block of T as numbers
template <class T>
std::vector<double> block(const Json& j) {
  const std::string bytes = unbase64(j.get<std::string>());
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return {v.begin(), v.end()};
}

// the data eldyn wrote into the page
Json page_data(const std::string& html_path) {
  const std::string html = slurp(html_path);
  const std::string open = "<script type=\"application/json\" id=\"eldyn-data\">";
  const size_t a = html.find(open) + open.size();
  return Json::parse(html.substr(a, html.find("</script>", a) - a));
}

// the pose [x, y, z, qx, qy, qz, qw] at p[o..o+6]
eldyn::Pose pose_at(const std::vector<double>& p, size_t o) {
  eldyn::Pose X = eldyn::Pose::Identity();
  X.translation() = Eigen::Vector3d(p[o], p[o + 1], p[o + 2]);
  X.linear() =
      Eigen::Quaterniond(p[o + 6], p[o + 3], p[o + 4], p[o + 5]).normalized().toRotationMatrix();
  return X;
}

// two poses agree to float32 display precision
void expect_near(const eldyn::Pose& a, const eldyn::Pose& b, const std::string& what) {
  EXPECT_LT((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), 2e-5) << what;
}

TEST_F(CliView, SlidersChainEldynsJointTransformsToItsForwardKinematics) {
  const std::string out = scratch_path("panda.html");
  const Outcome r = run({"view", model("panda.urdf"), "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = page_data(out);
  const eldyn::Model m = eldyn::load_model(model("panda.urdf"));
  const Json& sl = j.at("sliders");
  const int steps = sl.at("steps"), nb = m.num_bodies();
  const std::vector<double> local = block<float>(sl.at("local"));
  ASSERT_EQ(local.size(), static_cast<size_t>(nb * steps * 7));
  // a few slider settings: the page's chain of transforms against eldyn's forward kinematics
  eldyn::Data data(m);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(m.n());
    std::vector<int> s(m.n());
    for (int i = 0; i < m.n(); ++i) {
      s[i] = (37 * (trial + 1) * (i + 3)) % steps;
      const double lo = sl.at("lower")[i], hi = sl.at("upper")[i];
      q[i] = lo + (hi - lo) * s[i] / (steps - 1);
    }
    eldyn::forward_kinematics(m, data, q);
    std::vector<eldyn::Pose> world(nb);
    for (int b = 0; b < nb; ++b) {
      const eldyn::Pose X =
          pose_at(local, (b * steps + s[sl.at("body_coordinate")[b].get<int>()]) * 7);
      world[b] = m.parent(b) < 0 ? X : eldyn::Pose(world[m.parent(b)] * X);
      expect_near(world[b], data.X_world[b], "body " + std::to_string(b));
    }
  }
  EXPECT_EQ(j.at("joints").size(), 7u);
  EXPECT_EQ(j.at("bodies").size(), 7u);
}

TEST_F(CliView, RunPageHoldsTheCsvQExactlyAndEldynsPosesAtEachSample) {
  const std::string csv = scratch_path("ur5_run.csv"), out = scratch_path("ur5_run.html");
  ASSERT_EQ(run({"simulate", model("ur5.urdf"), "--duration", "0.05", "--out", csv}).code, 0);
  const Outcome r = run({"view", model("ur5.urdf"), "--run", csv, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const Json run_data = page_data(out).at("run");
  const std::vector<double> t = block<double>(run_data.at("t")),
                            q = block<double>(run_data.at("q"));
  const std::vector<double> poses = block<float>(run_data.at("poses"));
  const eldyn::Model m = eldyn::load_model(model("ur5.urdf"));
  const int n = m.n(), nb = m.num_bodies();
  ASSERT_EQ(t.size(), 51u);
  ASSERT_EQ(q.size(), t.size() * n);
  // the CSV's rows: t, then q_<joint> (simulate's first columns), equal to the page's exactly
  std::istringstream lines(slurp(csv));
  std::string line;
  std::getline(lines, line);
  eldyn::Data data(m);
  for (size_t k = 0; std::getline(lines, line); ++k) {
    std::istringstream fields(line);
    std::string f;
    std::getline(fields, f, ',');
    EXPECT_EQ(std::stod(f), t[k]);
    Eigen::VectorXd qk(n);
    for (int i = 0; i < n; ++i) {
      std::getline(fields, f, ',');
      qk[i] = std::stod(f);
      EXPECT_EQ(qk[i], q[k * n + i]);
    }
    eldyn::forward_kinematics(m, data, qk);
    for (int b = 0; b < nb; ++b)
      expect_near(pose_at(poses, (k * nb + b) * 7), data.X_world[b], "sample");
  }
  EXPECT_FALSE(run_data.at("groups").empty());
}

TEST_F(CliView, Ur5MeshesAreEmbeddedOnTheirBodies) {
  const std::string out = scratch_path("ur5_meshes.html");
  const Outcome r = run({"view", kUr5Meshes, "--out", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const Json j = page_data(out);
  ASSERT_EQ(j.at("meshes").size(), 7u);
  for (const Json& mesh : j.at("meshes")) EXPECT_EQ(mesh.at("format"), "dae");
  // base_link's visual on the root, the six others on the six bodies
  std::vector<int> bodies;
  for (const Json& v : j.at("visuals")) bodies.push_back(v.at("body"));
  EXPECT_EQ(bodies.size(), 7u);
  EXPECT_EQ(std::count(bodies.begin(), bodies.end(), -1), 1);
  // --no-meshes: the links drawn instead, nothing embedded
  ASSERT_EQ(run({"view", kUr5Meshes, "--no-meshes", "--out", out}).code, 0);
  EXPECT_TRUE(page_data(out).at("meshes").empty());
  EXPECT_FALSE(page_data(out).at("visuals").empty());
}

TEST_F(CliView, DhTableAndMjcfGetGeometry) {
  const std::string out = scratch_path("dh.html");
  ASSERT_EQ(
      run({"view", model("puma560.yaml"), "--allow-nonphysical", "--quiet", "--out", out}).code, 0);
  const Json dh = page_data(out);
  EXPECT_GE(dh.at("visuals").size(), 6u);
  for (const Json& v : dh.at("visuals")) EXPECT_EQ(v.at("type"), "cylinder");
  const std::string mjcf = std::string(ELDYN_TEST_DATA_DIR) + "/mjcf/features.xml";
  const Outcome r = run({"view", mjcf, "--quiet", "--out", out});
  if (r.code == 2 && r.err.find("MJCF") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.code, 0) << r.err;
  const Json mj = page_data(out);
  std::vector<std::string> types;
  for (const Json& v : mj.at("visuals")) types.push_back(v.at("type").get<std::string>());
  EXPECT_EQ(std::count(types.begin(), types.end(), "box"), 1) << mj.at("visuals").dump();
}

TEST_F(CliView, SimulateViewWritesThePageOfItsRun) {
  const std::string out = scratch_path("sim.html");
  const Outcome r = run({"simulate", model("two_link.urdf"), "--duration", "0.1", "--view", out});
  ASSERT_EQ(r.code, 0) << r.err;
  const Json run_data = page_data(out).at("run");
  EXPECT_EQ(run_data.at("samples"), 101);
}

// a URDF of one link whose visual is the mesh `uri`
std::string mesh_urdf(const std::string& name, const std::string& uri) {
  return scratch_file(name, R"(<robot name="m"><link name="base"/><link name="arm">
  <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  <visual><geometry><mesh filename=")" +
                                uri + R"("/></geometry></visual></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
  <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)");
}

// one error line naming `file` and saying `what`, exit code 2
void expect_error(const Outcome& r, const std::string& file, const std::string& what) {
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("error: " + file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST_F(CliView, BadMeshUnknownPackageAndMismatchedRunAreOneLineExitTwo) {
  const std::string out = scratch_path("bad.html");
  const std::string missing = mesh_urdf("missing_mesh.urdf", "meshes/missing.stl");
  expect_error(run({"view", missing, "--out", out}), missing, "no such file");
  const std::string unknown = mesh_urdf("unknown_pkg.urdf", "package://nopkg/arm.stl");
  expect_error(run({"view", unknown, "--out", out}), unknown, "unknown package 'nopkg'");
  const Outcome bad_dir =
      run({"view", unknown, "--package", "nopkg=/nonexistent/dir", "--out", out});
  EXPECT_EQ(bad_dir.code, 2);
  EXPECT_EQ(lines(bad_dir.err), 1) << bad_dir.err;
  // a run whose q columns are another robot's
  const std::string csv = scratch_file("other.csv", "t,q_a,q_b\n0,0,0\n0.1,0.1,0.2\n");
  expect_error(run({"view", model("two_link.urdf"), "--run", csv, "--out", out}), csv,
               "no column q_");
  const std::string text = scratch_file("text.csv", "t,q_joint1,q_joint2\n0,0,x\n");
  expect_error(run({"view", model("two_link.urdf"), "--run", text, "--out", out}), text,
               "not a finite number");
}

}  // namespace
