// A user's program compiled with -mavx2 -mfma against the library built for plain x86-64:
// Eigen's alignment and packed.hpp's 32-byte vectors must not change layouts or the heap
// between the two (CMakeLists.txt: EIGEN_MAX_ALIGN_BYTES, Data's out-of-line members). It
// loads the Panda, runs RNEA, CRBA and ABA through the packed code inlined here, and checks
// ABA(RNEA(qdd)) = qdd and M qdd = RNEA(qdd) - RNEA(0) to 1e-10 relative; exit 1 on failure.
#include <cstdio>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/load.hpp>

int main() {
  const eldyn::Model model = eldyn::load_model(ELDYN_MODELS_DIR "/panda.urdf");
  eldyn::Data data(model);
  const int n = model.n();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = 0.3 * i - 1.0;
    qd[i] = 0.5 - 0.1 * i;
    qdd[i] = 0.2 * i - 0.4;
  }
  eldyn::rnea(model, data, q, qd, qdd);
  const Eigen::VectorXd tau = data.tau;
  eldyn::aba(model, data, q, qd, tau);
  const double e_aba = (data.qdd - qdd).norm() / qdd.norm();
  eldyn::rnea(model, data, q, qd, Eigen::VectorXd::Zero(n));
  const Eigen::VectorXd bias = data.tau;
  eldyn::crba(model, data, q);
  const double e_crba = (data.M * qdd - (tau - bias)).norm() / tau.norm();
  eldyn::Data copy = data;  // copied and destroyed here, allocated by the library
  std::printf("ABA(RNEA(qdd)) - qdd: %.2e, M qdd - (RNEA - bias): %.2e, copy M(0,0) %.6f\n", e_aba,
              e_crba, copy.M(0, 0));
  return e_aba < 1e-10 && e_crba < 1e-10 && copy.M(0, 0) == data.M(0, 0) ? 0 : 1;
}
