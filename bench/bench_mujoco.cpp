// MuJoCo 2.2.2 (Debian). The model: mj_loadXML of the same URDF (MuJoCo's URDF importer; the
// root link is welded to the world, links welded by fixed joints are fused into their moving
// parent). After loading: gravity (0, 0, -9.81); dof_damping, dof_armature, dof_frictionloss,
// jnt_stiffness set to 0; contacts, constraints, limits, passive forces disabled (they do not
// enter the sequences below anyway). MuJoCo has no single call per quantity: each op is the
// cheapest sequence of MuJoCo's own pipeline stages that yields it, and all of it is timed,
// including copying the state into d->qpos/qvel/qacc (mju_copy, n doubles each):
//   rnea             mj_kinematics, mj_comPos, mj_comVel, mj_rne(flg_acc = 1) -> M qacc + C qd + g
//   crba             mj_kinematics, mj_comPos, mj_crb -> d->qM (MuJoCo's sparse lower-triangle
//                    layout, not a dense matrix; mj_fullM is used outside the timing to check it)
//   gravity          mj_kinematics, mj_comPos, zero cvel, cdof_dot and qvel (instead of
//                    mj_comVel), mj_rne(flg_acc = 0) -> g
//   coriolis_forces  on a copy of the model with gravity 0: mj_kinematics, mj_comPos, mj_comVel,
//                    mj_rne(flg_acc = 0) -> C qd
//   aba              MuJoCo has no ABA; its forward dynamics without constraints is
//                    mj_kinematics, mj_comPos, mj_crb, mj_factorM (sparse L^T D L), mj_comVel,
//                    mj_rne(flg_acc = 0) -> qfrc_bias, then mj_solveM(tau - qfrc_bias) -> qacc
//                    (what mj_forward computes as qacc_smooth, minus its other stages)
//   minv             mj_kinematics, mj_comPos, mj_crb, mj_factorM, mj_solveM on the n x n
//                    identity -> dense M^-1
//   jacobians        mj_kinematics, mj_comPos, then mj_jacBody (jacp, jacr: 3 x nv each, point
//                    = the body frame origin) for every body
//   rk4_step         on a copy of the model with opt.integrator = mjINT_RK4, timestep 1 ms:
//                    copy qpos and qvel, time = 0, mj_step (mj_forward, then 3 more
//                    mj_forwardSkip stages of mj_RungeKutta), contacts and constraints off as
//                    above: one RK4 step of the unactuated arm
//   coriolis_matrix, christoffel, rk4_ct_step: no MuJoCo function (not timed)
#include <mujoco/mujoco.h>

#include <memory>

#include "common.hpp"

namespace {

struct Ctx {
  bench::RobotSpec spec;
  mjModel* m = nullptr;
  mjModel* m0 = nullptr;  // gravity 0, for C qd
  mjModel* m4 = nullptr;  // RK4 integrator, 1 ms, for rk4_step
  mjData* d = nullptr;
  mjData* d0 = nullptr;
  mjData* d4 = nullptr;
  int nv = 0;
  std::vector<int> perm;
  std::vector<std::vector<double>> q, qd, qdd, tau;  // peer order
  std::vector<double> res, tmp, eye, Minv, jacp, jacr;
};

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<double> to_std(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}

void zero_passive(mjModel* m) {
  m->opt.gravity[0] = 0;
  m->opt.gravity[1] = 0;
  m->opt.gravity[2] = -9.81;
  for (int i = 0; i < m->nv; ++i)
    m->dof_damping[i] = m->dof_armature[i] = m->dof_frictionloss[i] = 0;
  for (int j = 0; j < m->njnt; ++j) m->jnt_stiffness[j] = 0;
  m->opt.disableflags |=
      mjDSBL_CONTACT | mjDSBL_CONSTRAINT | mjDSBL_LIMIT | mjDSBL_PASSIVE | mjDSBL_FRICTIONLOSS;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Options opt = bench::parse_options(argc, argv);
  bench::Checker check("mujoco");
  std::vector<std::unique_ptr<Ctx>> ctxs;
  for (const bench::RobotSpec& spec : bench::robots()) {
    auto c = std::make_unique<Ctx>();
    c->spec = spec;
    char err[1000] = "";
    c->m = mj_loadXML(bench::model_path(spec).c_str(), nullptr, err, sizeof err);
    if (!c->m) throw std::runtime_error(spec.name + ": mj_loadXML: " + err);
    zero_passive(c->m);
    c->m0 = mj_copyModel(nullptr, c->m);
    c->m0->opt.gravity[2] = 0;
    c->m4 = mj_copyModel(nullptr, c->m);
    c->m4->opt.integrator = mjINT_RK4;
    c->m4->opt.timestep = 1e-3;
    c->d = mj_makeData(c->m);
    c->d0 = mj_makeData(c->m0);
    c->d4 = mj_makeData(c->m4);
    const mjModel* m = c->m;
    const int nv = c->nv = m->nv;
    if (m->nq != nv || m->njnt != nv)
      throw std::runtime_error(spec.name + ": not all joints are 1-DoF");
    std::vector<std::string> names(static_cast<size_t>(nv));
    for (int j = 0; j < m->njnt; ++j) {
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
        throw std::runtime_error(spec.name + ": joint type not hinge/slide");
      names.at(static_cast<size_t>(m->jnt_dofadr[j])) = mj_id2name(m, mjOBJ_JOINT, j);
    }
    const bench::Reference ref = bench::read_reference(opt.out, spec.name);
    c->perm = bench::joint_permutation(ref, names);
    for (const bench::State& s : ref.states) {
      c->q.push_back(to_std(bench::to_peer(s.q, c->perm)));
      c->qd.push_back(to_std(bench::to_peer(s.qd, c->perm)));
      c->qdd.push_back(to_std(bench::to_peer(s.qdd, c->perm)));
      c->tau.push_back(to_std(bench::to_peer(s.tau, c->perm)));
    }
    c->res.assign(nv, 0);
    c->tmp.assign(nv, 0);
    c->eye.assign(static_cast<size_t>(nv * nv), 0);
    for (int i = 0; i < nv; ++i) c->eye[static_cast<size_t>(i * nv + i)] = 1;
    c->Minv.assign(static_cast<size_t>(nv * nv), 0);
    c->jacp.assign(static_cast<size_t>(3 * nv * m->nbody), 0);
    c->jacr.assign(static_cast<size_t>(3 * nv * m->nbody), 0);
    ctxs.push_back(std::move(c));
  }

  // The ops, as functions of (context, state index).
  using Fn = void (*)(Ctx*, int);
  const std::vector<std::pair<std::string, Fn>> fns = {
      {"rnea",
       [](Ctx* c, int i) {
         mjData* d = c->d;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mju_copy(d->qvel, c->qd[i].data(), c->nv);
         mju_copy(d->qacc, c->qdd[i].data(), c->nv);
         mj_kinematics(c->m, d);
         mj_comPos(c->m, d);
         mj_comVel(c->m, d);
         mj_rne(c->m, d, 1, c->res.data());
       }},
      {"crba",
       [](Ctx* c, int i) {
         mjData* d = c->d;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mj_kinematics(c->m, d);
         mj_comPos(c->m, d);
         mj_crb(c->m, d);
       }},
      {"gravity",
       [](Ctx* c, int i) {
         mjData* d = c->d;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mju_zero(d->qvel, c->nv);
         mj_kinematics(c->m, d);
         mj_comPos(c->m, d);
         mju_zero(d->cvel, 6 * c->m->nbody);
         mju_zero(d->cdof_dot, 6 * c->nv);
         mj_rne(c->m, d, 0, c->res.data());
       }},
      {"coriolis_forces",
       [](Ctx* c, int i) {
         mjData* d = c->d0;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mju_copy(d->qvel, c->qd[i].data(), c->nv);
         mj_kinematics(c->m0, d);
         mj_comPos(c->m0, d);
         mj_comVel(c->m0, d);
         mj_rne(c->m0, d, 0, c->res.data());
       }},
      {"aba",
       [](Ctx* c, int i) {
         mjData* d = c->d;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mju_copy(d->qvel, c->qd[i].data(), c->nv);
         mj_kinematics(c->m, d);
         mj_comPos(c->m, d);
         mj_crb(c->m, d);
         mj_factorM(c->m, d);
         mj_comVel(c->m, d);
         mj_rne(c->m, d, 0, d->qfrc_bias);
         mju_sub(c->tmp.data(), c->tau[i].data(), d->qfrc_bias, c->nv);
         mj_solveM(c->m, d, d->qacc, c->tmp.data(), 1);
       }},
      {"minv",
       [](Ctx* c, int i) {
         mjData* d = c->d;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mj_kinematics(c->m, d);
         mj_comPos(c->m, d);
         mj_crb(c->m, d);
         mj_factorM(c->m, d);
         mj_solveM(c->m, d, c->Minv.data(), c->eye.data(), c->nv);
       }},
      {"rk4_step",
       [](Ctx* c, int i) {
         mjData* d = c->d4;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mju_copy(d->qvel, c->qd[i].data(), c->nv);
         d->time = 0;
         mj_step(c->m4, d);
       }},
      {"jacobians",
       [](Ctx* c, int i) {
         mjData* d = c->d;
         mju_copy(d->qpos, c->q[i].data(), c->nv);
         mj_kinematics(c->m, d);
         mj_comPos(c->m, d);
         const int nb = c->m->nbody, n3 = 3 * c->nv;
         for (int b = 1; b < nb; ++b) mj_jacBody(c->m, d, &c->jacp[b * n3], &c->jacr[b * n3], b);
       }},
  };

  // Sanity check at state 0.
  for (const auto& up : ctxs) {
    Ctx* c = up.get();
    const std::string& r = c->spec.name;
    const bench::Reference ref = bench::read_reference(opt.out, r);
    const int nv = c->nv;
    auto vec = [&](const double* p) {
      return bench::from_peer(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(p, nv)), c->perm);
    };
    auto mat = [&](const double* p) {
      return bench::from_peer(Eigen::MatrixXd(Eigen::Map<const RowMat>(p, nv, nv)), c->perm);
    };
    for (const auto& [op, fn] : fns) {
      fn(c, 0);
      if (op == "rnea" || op == "gravity" || op == "coriolis_forces") {
        check.add(r, op, vec(c->res.data()), ref.values.at(op), "mj_rne");
      } else if (op == "crba") {
        std::vector<double> full(static_cast<size_t>(nv * nv));
        mj_fullM(c->m, full.data(), c->d->qM);
        check.add(r, op, mat(full.data()), ref.values.at(op), "mj_crb (qM via mj_fullM)");
      } else if (op == "aba") {
        check.add(r, op, vec(c->d->qacc), ref.values.at(op),
                  "mj_crb + mj_factorM + mj_rne + mj_solveM");
      } else if (op == "rk4_step") {
        Eigen::VectorXd x(2 * nv);
        x << vec(c->d4->qpos), vec(c->d4->qvel);
        check.add(r, op, x, ref.values.at(op), "mj_step, mjINT_RK4, 1 ms: (qpos, qvel)");
      } else if (op == "minv") {
        check.add(r, op, mat(c->Minv.data()), ref.values.at(op), "mj_solveM on I");
      } else if (op == "jacobians") {
        double worst = 0, scale = 1e-12;
        int matched = 0;
        for (int b = 1; b < c->m->nbody; ++b) {
          auto it = ref.jac.find(mj_id2name(c->m, mjOBJ_BODY, b));
          if (it == ref.jac.end()) continue;
          Eigen::MatrixXd J6(6, nv);
          J6.topRows(3) =
              Eigen::Map<const RowMat>(&c->jacp[static_cast<size_t>(b * 3 * nv)], 3, nv);
          J6.bottomRows(3) =
              Eigen::Map<const RowMat>(&c->jacr[static_cast<size_t>(b * 3 * nv)], 3, nv);
          worst = std::max(worst,
                           (bench::cols_from_peer(J6, c->perm) - it->second).cwiseAbs().maxCoeff());
          scale = std::max(scale, it->second.cwiseAbs().maxCoeff());
          ++matched;
        }
        check.add_rel(r, op, worst / scale,
                      "mj_jacBody, " + std::to_string(matched) + " of " +
                          std::to_string(c->m->nbody - 1) +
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
  return bench::run(argc, argv, opt, "mujoco", ops);
}
