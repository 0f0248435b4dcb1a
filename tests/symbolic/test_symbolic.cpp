// The symbolic engine (libeldyn_symbolic) against the closed form of the two-link arm and
// against the numeric textbook path (eldyn::lagrange) on every bundled model and on random
// robots: M, g, c_ijk, C, tau evaluated at random states, with numeric and with symbolic
// parameters; the identities (M symmetric, Mdot - 2C skew-symmetric, g = dP/dq) exactly.
#include <gtest/gtest.h>

#include <eldyn/io/urdf.hpp>
#include <eldyn/symbolic/derivation.hpp>
#include <eldyn/symbolic/report.hpp>
#include <map>
#include <string>

#include "expect.hpp"

namespace {

using eldyn::symbolic::Derivation;
using eldyn::symbolic::Evaluator;
using GiNaC::ex;
using GiNaC::numeric;

const std::string kModels = ELDYN_MODELS_DIR;

// the parameter symbol named `name` of a derivation with symbolic parameters
ex param(const Derivation& d, const std::string& name) {
  for (const auto& p : d.parameters)
    if (p.symbol.get_name() == name) return p.symbol;
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

// The closed form of tests/data/two_link_closed_form.md in the derivation's symbols, with
// c12 = c1 c2 - s1 s2 written out.
struct TwoLink {
  ex M[2][2], C[2][2], g[2], h;
};

TwoLink closed_form(const Derivation& d, ex m1, ex m2, ex l1, ex lc1, ex lc2, ex I1, ex I2, ex g0) {
  const ex c1 = d.c[0], c2 = d.c[1], s1 = d.s[0], s2 = d.s[1], qd1 = d.qd[0], qd2 = d.qd[1];
  const ex c12 = c1 * c2 - s1 * s2;
  TwoLink t;
  t.M[0][0] = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2;
  t.M[0][1] = t.M[1][0] = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2;
  t.M[1][1] = m2 * lc2 * lc2 + I2;
  t.h = -m2 * l1 * lc2 * s2;
  t.C[0][0] = t.h * qd2;
  t.C[0][1] = t.h * (qd1 + qd2);
  t.C[1][0] = -t.h * qd1;
  t.C[1][1] = 0;
  t.g[0] = (m1 * lc1 + m2 * l1) * g0 * c1 + m2 * lc2 * g0 * c12;
  t.g[1] = m2 * lc2 * g0 * c12;
  return t;
}

// every quantity of the derivation equals the closed form exactly
void expect_two_link(const Derivation& d, const TwoLink& t) {
  for (int a = 0; a < 2; ++a) {
    EXPECT_TRUE(d.reduce(d.g[a] - t.g[a]).is_zero()) << "g" << a + 1 << " = " << d.g[a];
    for (int b = 0; b < 2; ++b) {
      EXPECT_TRUE(d.reduce(d.M[a][b] - t.M[a][b]).is_zero())
          << "M" << a + 1 << b + 1 << " = " << d.M[a][b];
      EXPECT_TRUE(d.reduce(d.C[a][b] - t.C[a][b]).is_zero())
          << "C" << a + 1 << b + 1 << " = " << d.C[a][b];
    }
  }
  // c121 = c211 = c221 = h, c112 = -h, all others zero (christoffel[i][j][k] = c_ijk)
  std::map<std::array<int, 3>, ex> expected{
      {{0, 1, 0}, t.h}, {{1, 0, 0}, t.h}, {{1, 1, 0}, t.h}, {{0, 0, 1}, -t.h}};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) {
        const auto it = expected.find({i, j, k});
        const ex want = it == expected.end() ? ex(0) : it->second;
        EXPECT_TRUE(d.reduce(d.christoffel[i][j][k] - want).is_zero())
            << "c" << i + 1 << j + 1 << k + 1 << " = " << d.christoffel[i][j][k];
      }
}

TEST(Symbolic, TwoLinkIsExactlyTheClosedFormWithNumericParameters) {
  const eldyn::Model model = eldyn::load_model(kModels + "/two_link.urdf");
  const Derivation d = eldyn::symbolic::derive(model);
  EXPECT_TRUE(d.parameters.empty());
  // m1 = 2, m2 = 1.5, l1 = 1, lc1 = 0.5, lc2 = 0.4, I1 = 0.2, I2 = 0.1, g = 9.81, exactly
  const TwoLink t = closed_form(d, 2, numeric(3, 2), 1, numeric(1, 2), numeric(2, 5), numeric(1, 5),
                                numeric(1, 10), numeric(981, 100));
  expect_two_link(d, t);
  // as the closed form prints it: M11 = 2.54 + 1.2 c2, g1 = 24.525 c1 + 5.886 c12
  EXPECT_EQ(eldyn::symbolic::to_latex(d.pretty(d.M[0][0]), d), "2.54 + 1.2 c_{2}");
  EXPECT_EQ(eldyn::symbolic::to_latex(d.pretty(d.M[0][1]), d), "0.34 + 0.6 c_{2}");
  EXPECT_EQ(eldyn::symbolic::to_latex(d.pretty(d.M[1][1]), d), "0.34");
  EXPECT_EQ(eldyn::symbolic::to_latex(d.pretty(d.g[0]), d), "24.525 c_{1} + 5.886 c_{12}");
  EXPECT_EQ(eldyn::symbolic::to_latex(d.pretty(d.g[1]), d), "5.886 c_{12}");
  EXPECT_EQ(eldyn::symbolic::to_latex(d.pretty(d.C[0][1]), d),
            "-0.6 s_{2} \\left(\\dot{q}_{1} + \\dot{q}_{2}\\right)");
  ASSERT_EQ(d.sums.size(), 1u);
  for (const auto& e : {d.g[0], d.g[1], d.M[0][0], d.C[0][1]})
    EXPECT_TRUE((d.canonical(d.pretty(e)) - e).expand().is_zero()) << e;
}

TEST(Symbolic, TwoLinkIsExactlyTheClosedFormWithSymbolicParameters) {
  const eldyn::Model model = eldyn::load_model(kModels + "/two_link.urdf");
  eldyn::symbolic::DerivationOptions o;
  o.symbolic_parameters = true;
  const Derivation d = eldyn::symbolic::derive(model, o);
  // l1 is joint 2's offset p_{2,x}, lc_i the centre of mass r_{ci,x}, I_i the zz inertia
  const TwoLink t =
      closed_form(d, param(d, "m1"), param(d, "m2"), param(d, "p2x"), param(d, "rc1x"),
                  param(d, "rc2x"), param(d, "I1zz"), param(d, "I2zz"), param(d, "g0"));
  expect_two_link(d, t);
  // the factored coefficient of c2 in M11: 2 m2 l1 lc2
  const std::string m11 = eldyn::symbolic::to_latex(d.pretty(d.M[0][0]), d);
  EXPECT_NE(m11.find("2 m_{2} p_{2,x} r_{c2,x} c_{2}"), std::string::npos) << m11;
}

// ||a - b|| / max(||b||, floor)
double rel(const std::vector<double>& a, const std::vector<double>& b, double floor) {
  double num = 0, den = 0;
  for (size_t i = 0; i < a.size(); ++i) num += (a[i] - b[i]) * (a[i] - b[i]), den += b[i] * b[i];
  return std::sqrt(num) / std::max(std::sqrt(den), floor);
}

std::vector<double> vec(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// M, g, c_ijk, C, tau of the derivation at `states` random states of the robot against
// lagrange::inverse_dynamics, to 1e-10 relative
void expect_agrees(eldyn::testing::TestRobot& robot, const Derivation& d, int states,
                   const std::string& what) {
  eldyn::Data data(robot.model);
  const int n = robot.model.n();
  for (int s = 0; s < states; ++s) {
    const eldyn::testing::State x = eldyn::testing::random_state(robot.model, robot.rng);
    eldyn::lagrange::inverse_dynamics(robot.model, data, x.q, x.qd, x.qdd);
    const Evaluator at(d, vec(x.q), vec(x.qd), vec(x.qdd));
    std::vector<double> M, Mn, C, Cn, c, cn, g, gn, t, tn;
    for (int a = 0; a < n; ++a) {
      g.push_back(at(d.g[a]));
      gn.push_back(data.g[a]);
      t.push_back(at(d.tau[a]));
      tn.push_back(data.tau[a]);
      for (int b = 0; b < n; ++b) {
        M.push_back(at(d.M[a][b]));
        Mn.push_back(data.M(a, b));
        C.push_back(at(d.C[a][b]));
        Cn.push_back(data.C(a, b));
        for (int k = 0; k < n; ++k) {
          c.push_back(at(d.christoffel[a][b][k]));
          cn.push_back(data.christoffel[k](a, b));
        }
      }
    }
    const double m = data.M.norm(), v = x.qd.norm();
    const std::string where = robot.at(s) + ", " + what;
    EXPECT_LT(rel(M, Mn, m), 1e-10) << where << ": M";
    EXPECT_LT(rel(g, gn, m), 1e-10) << where << ": g";
    EXPECT_LT(rel(c, cn, m), 1e-10) << where << ": c_ijk";
    EXPECT_LT(rel(C, Cn, m * (1 + v)), 1e-10) << where << ": C";
    EXPECT_LT(rel(t, tn, m * (1 + v * v) + data.g.norm()), 1e-10) << where << ": tau";
  }
}

// N = Mdot - 2C skew-symmetric and M symmetric, exactly
void expect_skew(const Derivation& d, const std::string& where) {
  const size_t n = static_cast<size_t>(d.n);
  for (size_t k = 0; k < n; ++k)
    for (size_t j = 0; j < n; ++j) {
      EXPECT_TRUE((d.M[k][j] - d.M[j][k]).expand().is_zero()) << where;
      const ex N = d.Mdot[k][j] - 2 * d.C[k][j], Nt = d.Mdot[j][k] - 2 * d.C[j][k];
      EXPECT_TRUE((N + Nt).expand().is_zero()) << where << ": N" << k + 1 << j + 1;
    }
}

// ... and g = -sum m_i g0^T J_v,i exactly (this needs exact rotations: the bundled models,
// whose rotations are by multiples of pi/2, not the random robots' rounded ones)
void expect_identities(const Derivation& d, const std::string& where) {
  const size_t n = static_cast<size_t>(d.n);
  for (size_t k = 0; k < n; ++k) {
    ex gk = 0;
    for (size_t i = 0; i < d.mass.size(); ++i)  // every body (more than n with mimic joints)
      for (int r = 0; r < 3; ++r)
        gk -= d.mass[i] * d.gravity[r] * d.Jv[i][static_cast<size_t>(r)][k];
    EXPECT_TRUE(d.reduce(gk - d.g[k]).is_zero()) << where << ": g" << k + 1;
    for (size_t j = 0; j < n; ++j) {
      EXPECT_TRUE((d.M[k][j] - d.M[j][k]).expand().is_zero()) << where;
      const ex N = d.Mdot[k][j] - 2 * d.C[k][j], Nt = d.Mdot[j][k] - 2 * d.C[j][k];
      EXPECT_TRUE((N + Nt).expand().is_zero()) << where << ": N" << k + 1 << j + 1;
    }
  }
}

TEST(Symbolic, AgreesWithTheTextbookPathOnEveryBundledModel) {
  for (eldyn::testing::TestRobot& robot : eldyn::testing::bundled_robots(4101)) {
    const Derivation d = eldyn::symbolic::derive(robot.model);
    expect_agrees(robot, d, 3, "numeric parameters");
    // the pretty forms are the same functions
    const eldyn::testing::State x = eldyn::testing::random_state(robot.model, robot.rng);
    const Evaluator at(d, vec(x.q), vec(x.qd), vec(x.qdd));
    for (int a = 0; a < d.n; ++a) {
      const double g = at(d.g[a]), gp = at(d.pretty(d.g[a]));
      EXPECT_NEAR(gp, g, 1e-10 * (1 + std::abs(g))) << robot.name << ": pretty g" << a + 1;
    }
  }
}

TEST(Symbolic, SymbolicParametersAtTheModelsNumbersAgree) {
  eldyn::symbolic::DerivationOptions o;
  o.symbolic_parameters = true;
  for (eldyn::testing::TestRobot& robot : eldyn::testing::bundled_robots(4102)) {
    if (robot.model.n() > 6) continue;  // the 7-joint arms: AgreesWith... (numbers) only, for time
    const Derivation d = eldyn::symbolic::derive(robot.model, o);
    EXPECT_FALSE(d.parameters.empty());
    expect_agrees(robot, d, 2, "symbolic parameters");
  }
}

TEST(Symbolic, AgreesWithTheTextbookPathOnRandomRobots) {
  // small ones: their rotations are rationals of 12 digits, which makes long coefficients
  eldyn::testing::RandomRobotOptions opt;
  opt.max_joints = 4;
  for (eldyn::testing::TestRobot& robot : eldyn::testing::random_robots(4200, 8, opt)) {
    const Derivation d = eldyn::symbolic::derive(robot.model);
    expect_agrees(robot, d, 2, "numeric parameters");
    expect_skew(d, robot.at(0));
  }
  opt.max_joints = 3;
  eldyn::symbolic::DerivationOptions o;
  o.symbolic_parameters = true;
  for (eldyn::testing::TestRobot& robot : eldyn::testing::random_robots(4300, 4, opt)) {
    const Derivation d = eldyn::symbolic::derive(robot.model, o);
    expect_agrees(robot, d, 2, "symbolic parameters");
  }
}

TEST(Symbolic, IdentitiesHoldExactly) {
  for (const char* file : {"two_link.urdf", "puma560.yaml", "stanford.yaml"}) {
    const eldyn::Model model = eldyn::load_model(kModels + "/" + file);
    expect_identities(eldyn::symbolic::derive(model), file);
  }
}

// A chain j1, j2 with a revolute j3 that mimics j2 (multiplier -1, offset 0.3) and a pair of
// fingers: fa (prismatic, actuated) and fb, which mimics it (multiplier 0.5, offset 0.01),
// friction on every joint; `j3_mimic` replaces j3's <mimic> element.
std::string mimic_urdf(const std::string& j3_mimic) {
  const std::string inertial =
      R"(<inertial><mass value="0.5"/><origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/>)"
      R"(<inertia ixx="0.01" ixy="0.001" ixz="0" iyy="0.02" iyz="0.002" izz="0.015"/></inertial>)";
  const auto link = [&](const char* name) {
    return std::string("<link name=\"") + name + "\">" + inertial + "</link>";
  };
  const std::string limit = R"(<limit lower="-2" upper="2" effort="10" velocity="1"/>)";
  const std::string friction = R"(<dynamics damping="0.2" friction="0.1"/>)";
  return R"(<robot name="mimic"><link name="base"/>)" + link("a") + link("b") + link("c") +
         link("fa") + link("fb") +
         R"(<joint name="j1" type="revolute"><parent link="base"/><child link="a"/>)"
         R"(<axis xyz="0 0 1"/>)" +
         limit + friction +
         R"(</joint><joint name="j2" type="revolute"><parent link="a"/><child link="b"/>)"
         R"(<origin xyz="0.3 0 0" rpy="1.5708 0 0"/><axis xyz="0 0 1"/>)" +
         limit + friction +
         R"(</joint><joint name="j3" type="revolute"><parent link="b"/><child link="c"/>)"
         R"(<origin xyz="0.25 0 0"/><axis xyz="0 0 1"/>)" +
         limit + friction + j3_mimic +
         R"(</joint><joint name="fa" type="prismatic"><parent link="c"/><child link="fa"/>)"
         R"(<origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>)" +
         limit + friction +
         R"(</joint><joint name="fb" type="prismatic"><parent link="c"/><child link="fb"/>)"
         R"(<origin xyz="0.1 0 0"/><axis xyz="0 -1 0"/>)" +
         limit + friction + R"(<mimic joint="fa" multiplier="0.5" offset="0.01"/></joint></robot>)";
}

TEST(Symbolic, MimicModelsAreDerivedOnTheirCoordinates) {
  // theta = G q + b substituted: a revolute mimic of gain -1 with an offset, or of gain 2, a
  // prismatic one of gain 0.5, all with friction; and the Panda with its hand (fingers, gain 1)
  std::vector<eldyn::testing::TestRobot> robots;
  robots.push_back(
      {eldyn::load_urdf_string(mimic_urdf(R"(<mimic joint="j2" multiplier="-1" offset="0.3"/>)")),
       "mimic chain", 4201, std::mt19937_64(4201)});
  robots.push_back(
      {eldyn::load_urdf_string(mimic_urdf(R"(<mimic joint="j2" multiplier="2" offset="0"/>)")),
       "mimic chain, gain 2", 4203, std::mt19937_64(4203)});
  robots.push_back(
      {eldyn::load_model(std::string(ELDYN_TEST_DATA_DIR) + "/urdf/panda_with_hand.urdf"),
       "panda_with_hand.urdf", 4202, std::mt19937_64(4202)});
  for (eldyn::testing::TestRobot& robot : robots) {
    ASSERT_TRUE(robot.model.has_mimic_joints()) << robot.name;
    const Derivation d = eldyn::symbolic::derive(robot.model);
    ASSERT_EQ(d.n, robot.model.n()) << robot.name;
    EXPECT_EQ(d.Jv.size(), static_cast<size_t>(robot.model.num_bodies()));
    expect_agrees(robot, d, 3, "mimic joints");
    expect_identities(d, robot.name);
  }
  EXPECT_EQ(robots[0].model.n(), 3);
  // with symbolic parameters too
  eldyn::symbolic::DerivationOptions o;
  o.symbolic_parameters = true;
  expect_agrees(robots[0], eldyn::symbolic::derive(robots[0].model, o), 2,
                "mimic joints, symbolic parameters");
}

TEST(Symbolic, RevoluteMimicJointsOfFractionalGainsAreRefusedNamingTheJoint) {
  const eldyn::Model m = eldyn::load_urdf_string(
      mimic_urdf(R"(<mimic joint="j2" multiplier="0.5" offset="0"/>)"), {}, "m.urdf");
  try {
    eldyn::symbolic::derive(m);
    ADD_FAILURE() << "no error";
  } catch (const eldyn::ArgumentError& e) {
    EXPECT_EQ(std::string(e.what()),
              "m.urdf: joint 'j3' follows 'j2' with gain 0.5: the symbolic engine derives "
              "revolute mimic joints of integer gains up to 8 only (the sine of a fractional "
              "multiple of q is not a polynomial in s, c); lock it to derive the rest");
  }
}

TEST(Symbolic, PumaJointSumsAndStructure) {
  const eldyn::Model model = eldyn::load_model(kModels + "/puma560.yaml");
  const Derivation d = eldyn::symbolic::derive(model);
  // joints 2 and 3 have parallel axes: s23, c23
  ASSERT_EQ(d.sums.size(), 1u);
  EXPECT_EQ(d.sums[0].first, 1);
  EXPECT_EQ(d.sums[0].last, 2);
  // the zero columns of J_v,2: joints 3..6 do not move body 2
  for (size_t k = 2; k < 6; ++k)
    for (size_t r = 0; r < 3; ++r) EXPECT_TRUE(d.Jv[1][r][k].is_zero());
  // g1 = 0: joint 1 turns about gravity's axis
  EXPECT_TRUE(d.g[0].is_zero()) << d.g[0];
  // g2 and g3 in the joint sums: g3 has c23 and s23 only
  const ex g3 = d.pretty(d.g[2]);
  EXPECT_TRUE(g3.has(d.sums[0].c) || g3.has(d.sums[0].s)) << g3;
}

TEST(Symbolic, ExactRationalsFromTheModelsDecimals) {
  EXPECT_EQ(eldyn::symbolic::exact(0.4318 - 0.3638), numeric(17, 250));
  EXPECT_EQ(eldyn::symbolic::exact(9.81), numeric(981, 100));
  EXPECT_EQ(eldyn::symbolic::exact(-1.8e-3), numeric(-9, 5000));
  EXPECT_EQ(eldyn::symbolic::exact(0.0), numeric(0));
}

}  // namespace
