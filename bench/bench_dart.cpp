// DART 6.12 (Debian). The model: dart::utils::DartLoader on the same URDF, root link welded
// (RootJointType::FIXED), links without <inertial> massless (the bench models give every link
// one anyway), gravity (0, 0, -9.81); damping, spring stiffness and Coulomb friction of every
// DOF set to 0 (DART 6.12 has no armature). DART computes lazily: setPositions/Velocities mark
// its caches dirty, the getters recompute. Timed, for each op, the state set-up and the call:
//   rnea             setPositions, setVelocities, setAccelerations, computeInverseDynamics(
//                    no external, no damping, no spring forces); tau read per DOF (getForce)
//   crba             setPositions, getMassMatrix() (dense, full)
//   gravity          setPositions, getGravityForces()
//   coriolis_forces  setPositions, setVelocities, getCoriolisForces() = C(q, qd) qd
//   aba              setPositions, setVelocities, setForces(tau), computeForwardDynamics()
//                    (DART's articulated-body recursion); qdd read per DOF (getAcceleration)
//   minv             setPositions, getInvMassMatrix() (dense, from articulated inertias)
//   jacobians        setPositions, BodyNode::getWorldJacobian() for every body node (6 x the
//                    body's dependent DOFs, rows [w; v], point = the body origin, world axes)
//   coriolis_matrix, christoffel: no DART function (not timed)
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/DegreeOfFreedom.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <memory>

#include "common.hpp"

namespace {

struct Ctx {
  bench::RobotSpec spec;
  dart::dynamics::SkeletonPtr skel;
  int n = 0;
  std::vector<int> perm;
  std::vector<bench::State> states;  // peer order
  Eigen::VectorXd out;
  std::vector<dart::dynamics::DegreeOfFreedom*> dofs;
  std::vector<dart::dynamics::BodyNode*> bodies;
};

}  // namespace

int main(int argc, char** argv) {
  const bench::Options opt = bench::parse_options(argc, argv);
  bench::Checker check("dart");
  std::vector<std::unique_ptr<Ctx>> ctxs;
  for (const bench::RobotSpec& spec : bench::robots()) {
    auto c = std::make_unique<Ctx>();
    c->spec = spec;
    dart::utils::DartLoader::Options lo(
        nullptr, dart::utils::DartLoader::RootJointType::FIXED,
        dart::dynamics::Inertia(0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()));
    dart::utils::DartLoader loader(lo);
    c->skel = loader.parseSkeleton(dart::common::Uri::createFromPath(bench::model_path(spec)));
    if (!c->skel) throw std::runtime_error(spec.name + ": DartLoader failed");
    c->skel->setGravity(Eigen::Vector3d(0, 0, -9.81));
    const int n = c->n = static_cast<int>(c->skel->getNumDofs());
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) {
      dart::dynamics::DegreeOfFreedom* dof = c->skel->getDof(static_cast<size_t>(i));
      dof->setDampingCoefficient(0);
      dof->setSpringStiffness(0);
      dof->setCoulombFriction(0);
      if (dof->getJoint()->getNumDofs() != 1)
        throw std::runtime_error(spec.name + ": multi-DoF joint");
      names.push_back(dof->getJoint()->getName());
      c->dofs.push_back(dof);
    }
    for (size_t b = 0; b < c->skel->getNumBodyNodes(); ++b)
      c->bodies.push_back(c->skel->getBodyNode(b));
    const bench::Reference ref = bench::read_reference(opt.out, spec.name);
    c->perm = bench::joint_permutation(ref, names);
    for (const bench::State& s : ref.states)
      c->states.push_back({bench::to_peer(s.q, c->perm), bench::to_peer(s.qd, c->perm),
                           bench::to_peer(s.qdd, c->perm), bench::to_peer(s.tau, c->perm)});
    c->out = Eigen::VectorXd::Zero(n);
    ctxs.push_back(std::move(c));
  }

  using Fn = void (*)(Ctx*, int);
  const std::vector<std::pair<std::string, Fn>> fns = {
      {"rnea",
       [](Ctx* c, int i) {
         const bench::State& s = c->states[static_cast<size_t>(i)];
         c->skel->setPositions(s.q);
         c->skel->setVelocities(s.qd);
         c->skel->setAccelerations(s.qdd);
         c->skel->computeInverseDynamics(false, false, false);
         for (int k = 0; k < c->n; ++k) c->out[k] = c->dofs[static_cast<size_t>(k)]->getForce();
       }},
      {"crba",
       [](Ctx* c, int i) {
         c->skel->setPositions(c->states[static_cast<size_t>(i)].q);
         benchmark::DoNotOptimize(c->skel->getMassMatrix().data());
       }},
      {"gravity",
       [](Ctx* c, int i) {
         c->skel->setPositions(c->states[static_cast<size_t>(i)].q);
         benchmark::DoNotOptimize(c->skel->getGravityForces().data());
       }},
      {"coriolis_forces",
       [](Ctx* c, int i) {
         const bench::State& s = c->states[static_cast<size_t>(i)];
         c->skel->setPositions(s.q);
         c->skel->setVelocities(s.qd);
         benchmark::DoNotOptimize(c->skel->getCoriolisForces().data());
       }},
      {"aba",
       [](Ctx* c, int i) {
         const bench::State& s = c->states[static_cast<size_t>(i)];
         c->skel->setPositions(s.q);
         c->skel->setVelocities(s.qd);
         c->skel->setForces(s.tau);
         c->skel->computeForwardDynamics();
         for (int k = 0; k < c->n; ++k)
           c->out[k] = c->dofs[static_cast<size_t>(k)]->getAcceleration();
       }},
      {"minv",
       [](Ctx* c, int i) {
         c->skel->setPositions(c->states[static_cast<size_t>(i)].q);
         benchmark::DoNotOptimize(c->skel->getInvMassMatrix().data());
       }},
      {"jacobians",
       [](Ctx* c, int i) {
         c->skel->setPositions(c->states[static_cast<size_t>(i)].q);
         for (dart::dynamics::BodyNode* bn : c->bodies)
           benchmark::DoNotOptimize(bn->getWorldJacobian().data());
       }},
  };

  for (const auto& up : ctxs) {
    Ctx* c = up.get();
    const std::string& r = c->spec.name;
    const bench::Reference ref = bench::read_reference(opt.out, r);
    for (const auto& [op, fn] : fns) {
      fn(c, 0);
      if (op == "rnea" || op == "aba") {
        check.add(r, op, bench::from_peer(c->out, c->perm), ref.values.at(op),
                  op == "rnea" ? "computeInverseDynamics" : "computeForwardDynamics");
      } else if (op == "crba") {
        check.add(r, op, bench::from_peer(Eigen::MatrixXd(c->skel->getMassMatrix()), c->perm),
                  ref.values.at(op), "getMassMatrix");
      } else if (op == "minv") {
        check.add(r, op, bench::from_peer(Eigen::MatrixXd(c->skel->getInvMassMatrix()), c->perm),
                  ref.values.at(op), "getInvMassMatrix");
      } else if (op == "gravity") {
        check.add(r, op, bench::from_peer(Eigen::VectorXd(c->skel->getGravityForces()), c->perm),
                  ref.values.at(op), "getGravityForces");
      } else if (op == "coriolis_forces") {
        check.add(r, op, bench::from_peer(Eigen::VectorXd(c->skel->getCoriolisForces()), c->perm),
                  ref.values.at(op), "getCoriolisForces");
      } else if (op == "jacobians") {
        double worst = 0, scale = 1e-12;
        int matched = 0;
        for (dart::dynamics::BodyNode* bn : c->bodies) {
          auto it = ref.jac.find(bn->getName());
          if (it == ref.jac.end()) continue;
          const Eigen::MatrixXd Jw = c->skel->getWorldJacobian(bn);  // [w; v]
          Eigen::MatrixXd J6(6, c->n);
          J6.topRows(3) = Jw.bottomRows(3);
          J6.bottomRows(3) = Jw.topRows(3);
          worst = std::max(worst,
                           (bench::cols_from_peer(J6, c->perm) - it->second).cwiseAbs().maxCoeff());
          scale = std::max(scale, it->second.cwiseAbs().maxCoeff());
          ++matched;
        }
        check.add_rel(r, op, worst / scale,
                      "BodyNode::getWorldJacobian, " + std::to_string(matched) + " of " +
                          std::to_string(c->bodies.size()) +
                          " bodies matched by name (max abs diff / max |J|)");
      }
    }
  }
  check.write(opt.out);

  std::vector<bench::Op> ops;
  for (const auto& up : ctxs)
    for (const auto& [op, fn] : fns) {
      Ctx* c = up.get();
      Fn f = fn;
      ops.push_back({c->spec.name, op, [c, f](int i) { f(c, i); }});
    }
  return bench::run(argc, argv, opt, "dart", ops);
}
