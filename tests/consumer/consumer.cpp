// A user's program built against the installed library through find_package(eldyn), with
// whatever flags the user chooses (tests/consumer/run.sh builds it plain, with -mavx2 -mfma, and
// with AddressSanitizer): it needs no eldyn-specific flag, and its results must be bit for bit
// those of every other build. It loads the Panda, runs RNEA, CRBA, ABA, the Coriolis matrix,
// M^-1 and the textbook path, checks ABA(RNEA(qdd)) = qdd and M qdd = RNEA(qdd) - RNEA(0), copies
// and destroys a Data, and prints every result with 17 digits. Exit 1 on a failed check.
#include <cstdio>
#include <eldyn/eldyn.hpp>

namespace {

void print(const char* name, const Eigen::MatrixXd& m) {
  std::printf("%s", name);
  for (Eigen::Index k = 0; k < m.size(); ++k) std::printf(" %.17g", m.data()[k]);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MODEL\n");
    return 2;
  }
  const eldyn::Model model = eldyn::load_model(argv[1]);
  eldyn::Data data(model);
  const int n = model.n();
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {  // exact in binary, whatever the flags (no FMA contraction)
    q[i] = (3 * i - 10) / 16.0;
    qd[i] = (5 - i) / 8.0;
    qdd[i] = (2 * i - 4) / 8.0;
  }
  eldyn::rnea(model, data, q, qd, qdd);
  const Eigen::VectorXd tau = data.tau;
  print("tau", tau);
  eldyn::aba(model, data, q, qd, tau);
  print("qdd", data.qdd);
  const double e_aba = (data.qdd - qdd).norm() / qdd.norm();
  eldyn::rnea(model, data, q, qd, Eigen::VectorXd::Zero(n));
  const Eigen::VectorXd bias = data.tau;
  eldyn::crba(model, data, q);
  print("M", data.M);
  const double e_crba = (data.M * qdd - (tau - bias)).norm() / tau.norm();
  eldyn::recursive::coriolis_matrix(model, data, q, qd);
  print("C", data.C);
  eldyn::recursive::mass_matrix_inverse(model, data, q);
  print("Minv", data.Minv);
  eldyn::lagrange::inverse_dynamics(model, data, q, qd, qdd);
  print("lagrange_tau", data.tau);
  eldyn::Data copy = data;  // copied and destroyed here, allocated by the library
  copy = eldyn::Data(model);
  std::fprintf(stderr,
               "kernel variant %s; ABA(RNEA(qdd)) - qdd: %.2e, M qdd - (RNEA - bias): %.2e\n",
               eldyn::kernel_variant(), e_aba, e_crba);
  return e_aba < 1e-10 && e_crba < 1e-10 && copy.M.rows() == n ? 0 : 1;
}
