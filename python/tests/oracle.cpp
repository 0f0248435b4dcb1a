// The C++ values the pytest suite compares the Python module with: reads a request (JSON) on
// stdin, loads the model with the C++ loader and prints every quantity at every state (JSON,
// doubles in their shortest round-trip form). Arrays are row-major nested lists in the shapes
// of the Python API (docs/python.md): christoffel[i][j][k] = c_ijk, dM[k][i][j] = dM_ij/dq_k.
//   request: {"model": PATH, "options": {...loader options...}, "states": [{"q", "qd", "qdd",
//             "tau"}...]}
#include <eldyn/eldyn.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace {

using json = nlohmann::json;

// a vector as a list
json list(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// a matrix as a list of rows
json rows(const Eigen::MatrixXd& m) {
  json r = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) r.push_back(list(m.row(i).transpose()));
  return r;
}

// c[i][j][k] = c_ijk from data.christoffel[k](i, j)
json christoffel(const eldyn::Data& data) {
  const int n = data.n;
  json c = json::array();
  for (int i = 0; i < n; ++i) {
    json ci = json::array();
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd v(n);
      for (int k = 0; k < n; ++k) v[k] = data.christoffel[static_cast<size_t>(k)](i, j);
      ci.push_back(list(v));
    }
    c.push_back(ci);
  }
  return c;
}

// the loader options of the request, in the C++ structs
eldyn::LoadOptions options(const json& o) {
  eldyn::LoadOptions opt;
  opt.build.allow_nonphysical_inertia = o.value("allow_nonphysical_inertia", false);
  opt.build.ignore_friction = o.value("ignore_friction", false);
  opt.urdf.root = o.value("root", std::string());
  if (o.contains("tips")) opt.urdf.tips = o["tips"].get<std::vector<std::string>>();
  if (o.contains("locked_joints")) {
    for (auto& [k, v] : o["locked_joints"].items()) {
      opt.urdf.locked_joints[k] = v.get<double>();
      opt.mjcf.locked_joints[k] = v.get<double>();
    }
  }
  if (o.contains("gravity")) {
    const auto g = o["gravity"].get<std::vector<double>>();
    opt.urdf.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
  }
  opt.urdf.build = opt.mjcf.build = opt.build;
  return opt;
}

// every quantity of the recursive path at one state
void recursive_values(const eldyn::Model& m, eldyn::Data& d, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                      const Eigen::VectorXd& tau, json& r) {
  namespace rec = eldyn::recursive;
  eldyn::rnea(m, d, q, qd, qdd);
  r["rnea"] = list(d.tau);
  eldyn::crba(m, d, q);
  r["crba"] = rows(d.M);
  eldyn::aba(m, d, q, qd, tau);
  r["aba"] = list(d.qdd);
  rec::gravity(m, d, q);
  r["gravity"] = list(d.g);
  rec::coriolis_forces(m, d, q, qd);
  r["coriolis_forces"] = list(d.Cqd);
  rec::bias_forces(m, d, q, qd);
  r["bias_forces"] = list(d.b);
  rec::coriolis_transpose_forces(m, d, q, qd);
  r["coriolis_transpose_forces"] = list(d.CTqd);
  rec::coriolis_matrix(m, d, q, qd);
  r["coriolis_matrix"] = rows(d.C);
  rec::mass_matrix_dot(m, d, q, qd);
  r["mass_matrix_dot"] = rows(d.Mdot);
  rec::christoffel(m, d, q);
  r["christoffel"] = christoffel(d);
  rec::mass_matrix_inverse(m, d, q);
  r["minv"] = rows(d.Minv);
  rec::jacobians(m, d, q);
  r["jacobians"] = rows(d.J);
}

// every quantity of the textbook path at one state
void lagrange_values(const eldyn::Model& m, eldyn::Data& d, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                     const Eigen::VectorXd& tau, json& r) {
  namespace lag = eldyn::lagrange;
  lag::mass_matrix(m, d, q);
  r["M"] = rows(d.M);
  lag::mass_matrix_derivatives(m, d, q);
  json dM = json::array();
  for (const auto& D : d.dM) dM.push_back(rows(D));
  r["dM"] = dM;
  lag::christoffel(m, d, q);
  r["c"] = christoffel(d);
  lag::coriolis_matrix(m, d, q, qd);
  r["C"] = rows(d.C);
  lag::alternative_coriolis_matrix(m, d, q, qd);
  r["C_alt"] = rows(d.C);
  lag::mass_matrix_dot(m, d, q, qd);
  r["Mdot"] = rows(d.Mdot);
  lag::gravity(m, d, q);
  r["g"] = list(d.g);
  r["K"] = lag::kinetic_energy(m, d, q, qd);
  r["P"] = lag::potential_energy(m, d, q);
  lag::inverse_dynamics(m, d, q, qd, qdd);
  r["tau"] = list(d.tau);
  lag::forward_dynamics(m, d, q, qd, tau);
  r["qdd"] = list(d.qdd);
}

// kinematics at one state: every frame's pose and Jacobians, COM positions and Jacobians
void kinematic_values(const eldyn::Model& m, eldyn::Data& d, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, json& r) {
  const int n = m.n();
  json poses = json::array(), jac = json::array(), jac_local = json::array(),
       jac_world = json::array(), jdot = json::array();
  eldyn::Matrix6X J(6, n);
  for (int f = 0; f < static_cast<int>(m.frames().size()); ++f) {
    poses.push_back(rows(eldyn::frame_pose(m, d, q, f).matrix()));
    eldyn::frame_jacobian(m, d, q, f, J);
    jac.push_back(rows(J));
    eldyn::frame_jacobian(m, d, q, f, J, eldyn::ReferenceFrame::local);
    jac_local.push_back(rows(J));
    eldyn::frame_jacobian(m, d, q, f, J, eldyn::ReferenceFrame::world);
    jac_world.push_back(rows(J));
    const int body = m.frames()[static_cast<size_t>(f)].body;
    if (body < 0) {
      J.setZero();
    } else {
      const Eigen::Vector3d p = eldyn::frame_pose(m, d, q, f).translation();
      eldyn::point_jacobian_dot(m, d, q, qd, body, p, J);
    }
    jdot.push_back(rows(J));
  }
  r["frame_poses"] = poses;
  r["frame_jacobians"] = jac;
  r["frame_jacobians_local"] = jac_local;
  r["frame_jacobians_world"] = jac_world;
  r["frame_jacobians_dot"] = jdot;
  eldyn::com_jacobians(m, d, q);
  json com = json::array(), jv = json::array(), jw = json::array();
  for (int b = 0; b < m.num_bodies(); ++b) {
    com.push_back(list(d.com_world[static_cast<size_t>(b)]));
    jv.push_back(rows(d.Jv[static_cast<size_t>(b)]));
    jw.push_back(rows(d.Jw[static_cast<size_t>(b)]));
  }
  r["com_positions"] = com;
  r["Jv"] = jv;
  r["Jw"] = jw;
}

}  // namespace

int main() {
  const json request = json::parse(std::cin);
  const eldyn::Model model = eldyn::load_model(request["model"].get<std::string>(),
                                               options(request.value("options", json::object())));
  eldyn::Data data(model);
  json out = json::array();
  for (const auto& s : request["states"]) {
    const auto vec = [&](const char* key) {
      const auto v = s[key].get<std::vector<double>>();
      return Eigen::VectorXd(
          Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<long>(v.size())));
    };
    const Eigen::VectorXd q = vec("q"), qd = vec("qd"), qdd = vec("qdd"), tau = vec("tau");
    json r;
    recursive_values(model, data, q, qd, qdd, tau, r);
    lagrange_values(model, data, q, qd, qdd, tau, r);
    kinematic_values(model, data, q, qd, r);
    out.push_back(r);
  }
  std::cout << out.dump() << '\n';
}
