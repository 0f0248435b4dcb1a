// Orocos KDL 1.5.1 (Debian). The model: bench/kdl_convert.hpp (urdfdom -> KDL::Tree, chain
// root..tip). Gravity (0, 0, -9.81). What each op calls (the state is prepared as KDL::JntArray
// outside the timing):
//   rnea             ChainIdSolver_RNE::CartToJnt(q, qd, qdd, zero wrenches) -> tau
//                    tree20: TreeIdSolver_RNE::CartToJnt (the only KDL tree dynamics solver)
//   crba             ChainDynParam::JntToMass(q) -> M (KDL's composite-rigid-body loop)
//   gravity          ChainDynParam::JntToGravity(q) -> g (an RNEA with qd = qdd = 0)
//   coriolis_forces  ChainDynParam::JntToCoriolis(q, qd) -> C qd (an RNEA, gravity 0, qdd = 0)
//   aba              ChainFdSolver_RNE::CartToJnt(q, qd, tau, zero wrenches) -> qdd: not an
//                    ABA: JntToMass + RNEA bias + an LDL solve of M qdd = tau - bias
//   jacobians        ChainJntToJacSolver::JntToJac(q) -> the TIP Jacobian only (6 x n,
//                    reference point the tip origin, base axes): KDL has no all-links call
//   coriolis_matrix, christoffel, minv: no KDL function (not timed)
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <memory>

#include "common.hpp"
#include "kdl_convert.hpp"

namespace {

struct KState {
  KDL::JntArray q, qd, qdd, tau;
};

struct Ctx {
  bench::RobotSpec spec;
  bench_kdl::KdlModel km;
  std::vector<int> perm;
  std::vector<KState> states;
  std::unique_ptr<KDL::ChainIdSolver_RNE> id;
  std::unique_ptr<KDL::TreeIdSolver_RNE> tree_id;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainFdSolver_RNE> fd;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  KDL::Wrenches f_ext;
  KDL::WrenchMap f_ext_tree;
  KDL::JntArray out;
  KDL::JntSpaceInertiaMatrix M;
  KDL::Jacobian J;
};

KDL::JntArray to_jnt(const Eigen::VectorXd& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Options opt = bench::parse_options(argc, argv);
  bench::Checker check("kdl");
  const KDL::Vector grav(0, 0, -9.81);
  std::vector<std::unique_ptr<Ctx>> ctxs;
  for (const bench::RobotSpec& spec : bench::robots()) {
    auto c = std::make_unique<Ctx>();
    c->spec = spec;
    c->km = bench_kdl::build_kdl(bench::model_path(spec), spec.root, spec.tip);
    const bench::Reference ref = bench::read_reference(opt.out, spec.name);
    c->perm = bench::joint_permutation(ref, c->km.joint_names);
    for (const bench::State& s : ref.states)
      c->states.push_back(
          {to_jnt(bench::to_peer(s.q, c->perm)), to_jnt(bench::to_peer(s.qd, c->perm)),
           to_jnt(bench::to_peer(s.qdd, c->perm)), to_jnt(bench::to_peer(s.tau, c->perm))});
    const unsigned n = static_cast<unsigned>(ref.joints.size());
    c->out = KDL::JntArray(n);
    const KState& s0 = c->states[0];
    if (spec.tip.empty()) {
      c->tree_id = std::make_unique<KDL::TreeIdSolver_RNE>(c->km.tree, grav);
      c->tree_id->CartToJnt(s0.q, s0.qd, s0.qdd, c->f_ext_tree, c->out);
      check.add(spec.name, "rnea", bench::from_peer(Eigen::VectorXd(c->out.data), c->perm),
                ref.values.at("rnea"), "TreeIdSolver_RNE");
      check.note(spec.name, "others", "KDL has only inverse dynamics for trees: not timed");
    } else {
      const KDL::Chain& chain = c->km.chain;
      c->f_ext.assign(chain.getNrOfSegments(), KDL::Wrench::Zero());
      c->id = std::make_unique<KDL::ChainIdSolver_RNE>(chain, grav);
      c->dyn = std::make_unique<KDL::ChainDynParam>(chain, grav);
      c->fd = std::make_unique<KDL::ChainFdSolver_RNE>(chain, grav);
      c->jac = std::make_unique<KDL::ChainJntToJacSolver>(chain);
      c->M = KDL::JntSpaceInertiaMatrix(n);
      c->J = KDL::Jacobian(n);
      auto v = [&] { return Eigen::VectorXd(c->out.data); };  // chain order = eldyn order
      c->id->CartToJnt(s0.q, s0.qd, s0.qdd, c->f_ext, c->out);
      check.add(spec.name, "rnea", v(), ref.values.at("rnea"), "ChainIdSolver_RNE");
      c->dyn->JntToMass(s0.q, c->M);
      check.add(spec.name, "crba", Eigen::MatrixXd(c->M.data), ref.values.at("crba"),
                "ChainDynParam::JntToMass");
      c->dyn->JntToGravity(s0.q, c->out);
      check.add(spec.name, "gravity", v(), ref.values.at("gravity"), "ChainDynParam::JntToGravity");
      c->dyn->JntToCoriolis(s0.q, s0.qd, c->out);
      check.add(spec.name, "coriolis_forces", v(), ref.values.at("coriolis_forces"),
                "ChainDynParam::JntToCoriolis");
      c->fd->CartToJnt(s0.q, s0.qd, s0.tau, c->f_ext, c->out);
      check.add(spec.name, "aba", v(), ref.values.at("aba"), "ChainFdSolver_RNE");
      c->jac->JntToJac(s0.q, c->J);
      check.add(spec.name, "jacobians", Eigen::MatrixXd(c->J.data), ref.jac.at(spec.tip),
                "ChainJntToJacSolver, tip " + spec.tip + " only");
    }
    ctxs.push_back(std::move(c));
  }
  check.write(opt.out);

  std::vector<bench::Op> ops;
  for (const auto& up : ctxs) {
    Ctx* c = up.get();
    const std::string& r = c->spec.name;
    const auto& S = c->states;
    if (c->tree_id) {
      ops.push_back({r, "rnea", [c, &S](int i) {
                       c->tree_id->CartToJnt(S[i].q, S[i].qd, S[i].qdd, c->f_ext_tree, c->out);
                     }});
      continue;
    }
    ops.push_back({r, "rnea", [c, &S](int i) {
                     c->id->CartToJnt(S[i].q, S[i].qd, S[i].qdd, c->f_ext, c->out);
                   }});
    ops.push_back({r, "crba", [c, &S](int i) { c->dyn->JntToMass(S[i].q, c->M); }});
    ops.push_back({r, "gravity", [c, &S](int i) { c->dyn->JntToGravity(S[i].q, c->out); }});
    ops.push_back(
        {r, "coriolis_forces", [c, &S](int i) { c->dyn->JntToCoriolis(S[i].q, S[i].qd, c->out); }});
    ops.push_back({r, "aba", [c, &S](int i) {
                     c->fd->CartToJnt(S[i].q, S[i].qd, S[i].tau, c->f_ext, c->out);
                   }});
    ops.push_back({r, "jacobians", [c, &S](int i) { c->jac->JntToJac(S[i].q, c->J); }});
  }
  return bench::run(argc, argv, opt, "kdl", ops);
}
