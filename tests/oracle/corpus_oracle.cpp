// eldyn_corpus_oracle FILE [model flags]: eldyn's M, g and tau of a published robot file against
// an independent library, for scripts/corpus-sweep. Prints one JSON object on stdout.
//
//   URDF, .xacro  every chain root..tip (one per tip body of the model the flags make) against
//                 Orocos KDL: the URDF text (a .xacro expanded by eldyn::expand_xacro) parsed by
//                 urdfdom and turned into a KDL chain as ROS kdl_parser does (urdf_to_kdl.hpp),
//                 the links welded off the path lumped into it as eldyn's tips lump them.
//   MJCF          the model against MuJoCo's mj_crb and mj_rne on the file as the linked MuJoCo
//                 compiles it; a file written for a newer MuJoCo is mended by this program
//                 (not by eldyn's loader): the attributes and elements below removed, which
//                 carry no M, C or g, compiler autolimits="true" (MuJoCo 2.3's default) set.
//
// The flags are eldyn's: --root, --tip, --lock J=V, --allow-nonphysical, --package N=D,
// --xacro-arg N=V (the ones the sweep passed to `eldyn info`). Friction is dropped on both sides
// (KDL has none; MuJoCo's passive forces and frictionloss are not in mj_rne). A joint of the
// oracle that eldyn does not move (locked, or above the root) is held at its lock value or at
// its reference; eldyn's q is mapped through its coordinate map (mimic joints).
//
// Relative difference, the worst over the states and quantities: |eldyn - oracle| / |oracle|
// (Frobenius / Euclidean norms), for g and tau with the floor |M| (the torque of a unit
// acceleration), so that a gravity vector of zero (every axis vertical) is not divided by 0.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/load.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#if ELDYN_ORACLE_KDL
#include <urdf_parser/urdf_parser.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "../kdl/urdf_to_kdl.hpp"
#endif
#if ELDYN_ORACLE_MUJOCO
#include <mujoco/mujoco.h>
#include <tinyxml2.h>
#endif

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Args {
  std::string file;
  std::string root;
  std::vector<std::string> tips;
  std::map<std::string, double> locks;
  std::map<std::string, std::string> packages, xacro_args;
  bool allow_nonphysical = false;
  int states = 5;
};

std::pair<std::string, std::string> split_assignment(const std::string& flag,
                                                     const std::string& value) {
  const size_t eq = value.find('=');
  if (eq == std::string::npos)
    throw std::runtime_error(flag + " " + value + ": expected NAME=VALUE");
  return {value.substr(0, eq), value.substr(eq + 1)};
}

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--root") {
      a.root = value();
    } else if (arg == "--tip") {
      a.tips.push_back(value());
    } else if (arg == "--lock") {
      const auto [name, v] = split_assignment(arg, value());
      a.locks[name] = std::stod(v);
    } else if (arg == "--package") {
      const auto [name, v] = split_assignment(arg, value());
      a.packages[name] = v;
    } else if (arg == "--xacro-arg") {
      const auto [name, v] = split_assignment(arg, value());
      a.xacro_args[name] = v;
    } else if (arg == "--allow-nonphysical") {
      a.allow_nonphysical = true;
    } else if (arg == "--states") {
      a.states = std::stoi(value());
    } else if (!arg.empty() && arg[0] == '-') {
      throw std::runtime_error("unknown option " + arg);
    } else {
      a.file = arg;
    }
  }
  if (a.file.empty()) throw std::runtime_error("usage: eldyn_corpus_oracle FILE [eldyn flags]");
  return a;
}

eldyn::LoadOptions load_options(const Args& a, const std::string& root,
                                const std::vector<std::string>& tips) {
  eldyn::LoadOptions o;
  o.build.allow_nonphysical_inertia = a.allow_nonphysical;
  o.build.ignore_friction = true;
  o.xacro.packages = a.packages;
  o.xacro.args = a.xacro_args;
  const eldyn::ModelFormat format = eldyn::model_format(a.file);
  if (format == eldyn::ModelFormat::mjcf) {
    o.mjcf.root = root;
    o.mjcf.tips = tips;
    o.mjcf.locked_joints = a.locks;
  } else {
    o.urdf.root = root;
    o.urdf.tips = tips;
    o.urdf.locked_joints = a.locks;
  }
  return o;
}

// ---------------------------------------------------------------------------------------------
// The comparison, for any oracle that computes in its own joint space.

/// An oracle's dynamics in its own coordinates (nq positions, nv velocities), and where each of
/// eldyn's bodies' joints is in them.
struct Oracle {
  Eigen::VectorXd qpos0;  ///< the oracle's state where eldyn does not move it
  int nv = 0;
  std::vector<int> qpos_index, dof_index;  ///< per eldyn body
  std::function<Eigen::MatrixXd(const Eigen::VectorXd&)> mass_matrix;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> gravity;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&,
                                const Eigen::VectorXd&)>
      inverse_dynamics;
};

/// The oracle's position index and velocity index of each eldyn body's joint, by name (-1 when
/// the oracle has no such joint).
void index_bodies(const eldyn::Model& model, const std::function<int(const std::string&)>& qpos,
                  const std::function<int(const std::string&)>& dof, Oracle& o) {
  for (int j = 0; j < model.num_bodies(); ++j) {
    o.qpos_index.push_back(qpos(model.body(j).joint_name));
    o.dof_index.push_back(dof(model.body(j).joint_name));
    if (o.qpos_index.back() < 0 || o.dof_index.back() < 0)
      throw std::runtime_error("the oracle has no joint '" + model.body(j).joint_name + "'");
  }
}

Eigen::VectorXd random_q(const eldyn::Model& model, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  Eigen::VectorXd q(model.n());
  const bool one_to_one = model.n() == model.num_bodies();
  for (int i = 0; i < model.n(); ++i) {
    const eldyn::JointLimits& l = model.body(i).limits;
    const bool limited = one_to_one && l.has_position && l.lower < l.upper &&
                         std::isfinite(l.lower) && std::isfinite(l.upper);
    const double lo = limited ? l.lower : -kPi, hi = limited ? l.upper : kPi;
    q[i] = lo + (hi - lo) * unit(rng);
  }
  return q;
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double floor) {
  return (a - b).norm() / std::max({b.norm(), floor, 1e-300});
}

/// The worst relative difference of M, g, tau over `states` random states.
double compare(const eldyn::Model& model, const Oracle& o, int states, std::uint64_t seed) {
  const Eigen::MatrixXd G = model.coordinate_map();
  const Eigen::VectorXd b = model.coordinate_offset();
  const int nb = model.num_bodies();
  // P: eldyn's body joints -> the oracle's velocities
  Eigen::MatrixXd P = Eigen::MatrixXd::Zero(o.nv, nb);
  for (int j = 0; j < nb; ++j) P(o.dof_index[static_cast<size_t>(j)], j) = 1;
  const Eigen::MatrixXd PG = P * G;
  eldyn::Data data(model);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> vel(-2, 2);
  double worst = 0;
  for (int s = 0; s < states; ++s) {
    const Eigen::VectorXd q = random_q(model, rng);
    Eigen::VectorXd qd(model.n()), qdd(model.n());
    for (int i = 0; i < model.n(); ++i) qd[i] = vel(rng), qdd[i] = vel(rng);
    Eigen::VectorXd qpos = o.qpos0;
    const Eigen::VectorXd joints = G * q + b;
    for (int j = 0; j < nb; ++j) qpos[o.qpos_index[static_cast<size_t>(j)]] = joints[j];

    const Eigen::MatrixXd M_o = PG.transpose() * o.mass_matrix(qpos) * PG;
    eldyn::recursive::mass_matrix(model, data, q);
    const double scale = M_o.norm();
    worst = std::max(worst, rel(data.M, M_o, 0));
    eldyn::recursive::gravity(model, data, q);
    worst = std::max(worst, rel(data.g, PG.transpose() * o.gravity(qpos), scale));
    eldyn::recursive::inverse_dynamics(model, data, q, qd, qdd);
    const Eigen::VectorXd tau_o = PG.transpose() * o.inverse_dynamics(qpos, PG * qd, PG * qdd);
    worst = std::max(worst, rel(data.tau, tau_o, scale));
  }
  return worst;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// The result for one oracle: how many models were compared, the worst difference and where,
/// and what could not be compared, and why.
struct Result {
  int compared = 0;
  double max_rel_diff = 0;
  std::string worst;
  std::vector<std::string> skipped;

  void add(const std::string& what, double d) {
    ++compared;
    if (d >= max_rel_diff) max_rel_diff = d, worst = what;
  }
  std::string json() const {
    std::ostringstream out;
    out << "{\"compared\": " << compared << ", \"max_rel_diff\": " << max_rel_diff
        << ", \"worst\": " << json_string(worst) << ", \"skipped\": [";
    for (size_t i = 0; i < skipped.size(); ++i) out << (i ? ", " : "") << json_string(skipped[i]);
    out << "]}";
    return out.str();
  }
};

// ---------------------------------------------------------------------------------------------
// KDL

#if ELDYN_ORACLE_KDL
// Attribute values as XML normalizes them (a line break or a tab is a space), without spaces at
// their ends: urdfdom reads "3e-11<newline>" as no number and leaves the link massless, logging
// an error, where eldyn reads the number (Unitree's Dex2-5 hands).
std::string normalized_attributes(const std::string& xml) {
  std::string out;
  out.reserve(xml.size());
  for (size_t i = 0; i < xml.size(); ++i) {
    out += xml[i];
    if (xml[i] != '"' || i == 0 || xml[i - 1] != '=') continue;
    const size_t end = xml.find('"', i + 1);
    if (end == std::string::npos) break;
    std::string v = xml.substr(i + 1, end - i - 1);
    if (v.find('<') == std::string::npos) {  // a value, not text between elements
      for (char& c : v)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
      const size_t first = v.find_first_not_of(' '), last = v.find_last_not_of(' ');
      v = first == std::string::npos ? "" : v.substr(first, last - first + 1);
    }
    out += v + '"';
    i = end;
  }
  return out;
}

std::string urdf_text(const Args& a) {
  if (eldyn::model_format(a.file) == eldyn::ModelFormat::urdf && a.file.size() > 6 &&
      a.file.substr(a.file.size() - 6) == ".xacro") {
    eldyn::XacroOptions x;
    x.packages = a.packages;
    x.args = a.xacro_args;
    return eldyn::expand_xacro(a.file, x);
  }
  std::ifstream in(a.file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Oracle kdl_oracle(const eldyn_kdl::KdlModel& kdl, const eldyn::Model& model,
                  const std::map<std::string, double>& locks) {
  const KDL::Chain& chain = kdl.chain;
  const int n = static_cast<int>(chain.getNrOfJoints());
  Oracle o;
  o.nv = n;
  o.qpos0 = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    const auto lock = locks.find(kdl.joint_names[static_cast<size_t>(k)]);
    if (lock != locks.end()) o.qpos0[k] = lock->second;
  }
  auto index = [&](const std::string& name) {
    const auto it = std::find(kdl.joint_names.begin(), kdl.joint_names.end(), name);
    return it == kdl.joint_names.end() ? -1 : static_cast<int>(it - kdl.joint_names.begin());
  };
  index_bodies(model, index, index, o);
  const KDL::Vector g0(0, 0, -9.81);
  auto dyn = std::make_shared<KDL::ChainDynParam>(chain, g0);
  auto rne = std::make_shared<KDL::ChainIdSolver_RNE>(chain, g0);
  const unsigned segments = chain.getNrOfSegments();
  auto arr = [n](const Eigen::VectorXd& v) {
    KDL::JntArray a(static_cast<unsigned>(n));
    a.data = v;
    return a;
  };
  o.mass_matrix = [=](const Eigen::VectorXd& q) {
    KDL::JntSpaceInertiaMatrix H(static_cast<unsigned>(n));
    if (dyn->JntToMass(arr(q), H) < 0) throw std::runtime_error("KDL JntToMass failed");
    return Eigen::MatrixXd(H.data);
  };
  o.gravity = [=](const Eigen::VectorXd& q) {
    KDL::JntArray g(static_cast<unsigned>(n));
    if (dyn->JntToGravity(arr(q), g) < 0) throw std::runtime_error("KDL JntToGravity failed");
    return Eigen::VectorXd(g.data);
  };
  o.inverse_dynamics = [=](const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                           const Eigen::VectorXd& qdd) {
    KDL::JntArray tau(static_cast<unsigned>(n));
    const KDL::Wrenches none(segments, KDL::Wrench::Zero());
    if (rne->CartToJnt(arr(q), arr(qd), arr(qdd), none, tau) < 0)
      throw std::runtime_error("KDL ChainIdSolver_RNE failed");
    return Eigen::VectorXd(tau.data);
  };
  return o;
}

/// Every chain from the root to a tip body of the model the flags make.
Result kdl_compare(const Args& a, const eldyn::Model& full) {
  Result r;
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(normalized_attributes(urdf_text(a)));
  if (!urdf) {
    r.skipped.push_back("urdfdom does not parse the file");
    return r;
  }
  std::set<int> bodies;
  for (const int f : eldyn::tip_frames(full)) {
    const eldyn::Frame& frame = full.frames()[static_cast<size_t>(f)];
    if (frame.body < 0 || !bodies.insert(frame.body).second) continue;
    const std::string what = full.root_name() + ".." + frame.name;
    try {
      if (!urdf->getLink(frame.name)) throw std::runtime_error("no link '" + frame.name + "'");
      const eldyn_kdl::KdlModel kdl =
          eldyn_kdl::build_kdl_chain(*urdf, full.root_name(), frame.name, a.file);
      const eldyn::Model model = eldyn::load_model(a.file, load_options(a, a.root, {frame.name}));
      const Oracle o = kdl_oracle(kdl, model, a.locks);
      r.add(what, compare(model, o, a.states, 20261221u + static_cast<unsigned>(f)));
    } catch (const std::exception& e) {
      r.skipped.push_back(what + ": " + e.what());
    }
  }
  return r;
}
#endif

// ---------------------------------------------------------------------------------------------
// MuJoCo

#if ELDYN_ORACLE_MUJOCO
// What a newer MuJoCo reads and 2.2.2 does not, none of it a mass, an inertia, a joint or a
// body's pose: actuator gains, gravity compensation (a passive force, not in mj_rne), force
// ranges, plugins.
const std::set<std::string> kNewAttributes = {
    "kv",       "dampratio",         "inheritrange", "actuatorfrcrange", "actuatorgravcomp",
    "gravcomp", "actuatorfrclimited"};
const std::set<std::string> kNewElements = {"extension", "plugin"};

void strip(tinyxml2::XMLElement* e) {
  for (const std::string& a : kNewAttributes) e->DeleteAttribute(a.c_str());
  for (tinyxml2::XMLElement* c = e->FirstChildElement(); c;) {
    tinyxml2::XMLElement* next = c->NextSiblingElement();
    if (kNewElements.count(c->Name()))
      e->DeleteChild(c);
    else
      strip(c);
    c = next;
  }
}

/// The file mended into a copy next to it (its includes too, so that meshes and includes are
/// found where the file names them); the copies' paths in `made`, removed by the caller.
std::string mend_copy(const std::string& path, bool main, std::vector<std::string>& made) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(path + ": tinyxml2 cannot read it");
  tinyxml2::XMLElement* root = doc.RootElement();
  strip(root);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::vector<tinyxml2::XMLElement*> stack = {root};
  while (!stack.empty()) {
    tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    if (std::string(e->Name()) == "include" && e->Attribute("file")) {
      const std::string inc = (dir / e->Attribute("file")).string();
      const std::string copy = mend_copy(inc, false, made);
      e->SetAttribute("file", std::filesystem::relative(copy, dir).string().c_str());
    }
    if (std::string(e->Name()) == "option" && e->Attribute("integrator", "implicitfast"))
      e->DeleteAttribute("integrator");
    for (tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      stack.push_back(c);
  }
  if (main) {
    tinyxml2::XMLElement* compiler = root->FirstChildElement("compiler");
    if (!compiler) compiler = root->InsertNewChildElement("compiler");
    if (!compiler->Attribute("autolimits")) compiler->SetAttribute("autolimits", "true");
  }
  const std::string copy = path + ".oracle-mended.xml";
  if (doc.SaveFile(copy.c_str()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(copy + ": cannot write it");
  made.push_back(copy);
  return copy;
}

mjModel* compile(const std::string& path, std::string& how) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (m) {
    how = "as written";
    return m;
  }
  std::vector<std::string> made;
  try {
    const std::string copy = mend_copy(path, true, made);
    m = mj_loadXML(copy.c_str(), nullptr, error, sizeof error);
  } catch (const std::exception& e) {
    std::snprintf(error, sizeof error, "%s", e.what());
  }
  for (const std::string& f : made) std::filesystem::remove(f);
  if (!m) {
    std::string e = error;
    std::replace(e.begin(), e.end(), '\n', ' ');
    throw std::runtime_error("MuJoCo " + std::to_string(mj_version()) +
                             " does not compile it: " + e);
  }
  how = "mended";
  return m;
}

int mj_joint(const mjModel* m, const std::string& name) {
  int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
  if (id < 0 && name.rfind("joint", 0) == 0 && name.size() > 5 &&
      name.find_first_not_of("0123456789", 5) == std::string::npos)
    id = std::stoi(name.substr(5));  // eldyn names an unnamed joint joint<id>
  return id;
}

Oracle mujoco_oracle(const Args& a, const eldyn::Model& model, std::shared_ptr<mjModel> m);

Result mujoco_compare(const Args& a, const eldyn::Model& model) {
  Result r;
  if (!a.tips.empty()) {
    r.skipped.push_back("--tip drops sub-trees whose inertia MuJoCo keeps: not compared");
    return r;
  }
  std::string how;
  std::shared_ptr<mjModel> m;
  try {
    m.reset(compile(a.file, how), mj_deleteModel);
  } catch (const std::exception& e) {
    r.skipped.push_back(e.what());
    return r;
  }
  try {
    r.add(model.name() + " (" + how + ")",
          compare(model, mujoco_oracle(a, model, m), a.states, 20261221u));
  } catch (const std::exception& e) {
    r.skipped.push_back(e.what());
  }
  return r;
}

Oracle mujoco_oracle(const Args& a, const eldyn::Model& model, std::shared_ptr<mjModel> m) {
  std::shared_ptr<mjData> d(mj_makeData(m.get()), mj_deleteData);
  Oracle o;
  o.nv = m->nv;
  o.qpos0 = Eigen::Map<const Eigen::VectorXd>(m->qpos0, m->nq);
  for (const auto& [name, value] : a.locks) {
    const int j = mj_joint(m.get(), name);
    if (j >= 0) o.qpos0[m->jnt_qposadr[j]] = value;
  }
  index_bodies(
      model,
      [&](const std::string& n) {
        const int j = mj_joint(m.get(), n);
        return j < 0 ? -1 : m->jnt_qposadr[j];
      },
      [&](const std::string& n) {
        const int j = mj_joint(m.get(), n);
        return j < 0 ? -1 : m->jnt_dofadr[j];
      },
      o);
  const int nv = m->nv, nq = m->nq;
  auto set = [=](const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
    mju_copy(d->qpos, q.data(), nq);
    mju_copy(d->qvel, qd.data(), nv);
    mju_copy(d->qacc, qdd.data(), nv);
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    mj_comVel(m.get(), d.get());
  };
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nv);
  o.mass_matrix = [=](const Eigen::VectorXd& q) {
    set(q, zero, zero);
    mj_crb(m.get(), d.get());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv, nv);
    mj_fullM(m.get(), M.data(), d->qM);
    return Eigen::MatrixXd(M);
  };
  o.gravity = [=](const Eigen::VectorXd& q) {
    set(q, zero, zero);
    Eigen::VectorXd g(nv);
    mj_rne(m.get(), d.get(), 0, g.data());
    return g;
  };
  o.inverse_dynamics = [=](const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                           const Eigen::VectorXd& qdd) {
    set(q, qd, qdd);
    Eigen::VectorXd tau(nv);
    mj_rne(m.get(), d.get(), 1, tau.data());
    for (int i = 0; i < nv; ++i) tau[i] += m->dof_armature[i] * qdd[i];  // mj_crb's, not mj_rne's
    return tau;
  };
  return o;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse_args(argc, argv);
    const eldyn::Model model = eldyn::load_model(a.file, load_options(a, a.root, a.tips));
    std::printf("{\"n\": %d", model.n());
    const bool mjcf = eldyn::model_format(a.file) == eldyn::ModelFormat::mjcf;
#if ELDYN_ORACLE_KDL
    if (!mjcf) std::printf(", \"kdl\": %s", kdl_compare(a, model).json().c_str());
#endif
#if ELDYN_ORACLE_MUJOCO
    if (mjcf) std::printf(", \"mujoco\": %s", mujoco_compare(a, model).json().c_str());
#endif
    std::printf("}\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
