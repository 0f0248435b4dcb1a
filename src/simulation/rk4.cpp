// The classic fourth-order Runge-Kutta step (closed_loop.hpp).
#include "closed_loop.hpp"

namespace eldyn::simulation::detail {

void rk4_step(ClosedLoop& f, double t, double h, Eigen::VectorXd& x, FixedStepBuffers& b) {
  // k1 = f(t, x), k2 = f(t + h/2, x + h/2 k1), k3 = f(t + h/2, x + h/2 k2), k4 = f(t + h, x + h k3)
  f.derivative(t, x, b.k1);
  b.x_stage = x + (0.5 * h) * b.k1;
  f.derivative(t + 0.5 * h, b.x_stage, b.k2);
  b.x_stage = x + (0.5 * h) * b.k2;
  f.derivative(t + 0.5 * h, b.x_stage, b.k3);
  b.x_stage = x + h * b.k3;
  f.derivative(t + h, b.x_stage, b.k4);
  // x(t + h) = x + h/6 (k1 + 2 k2 + 2 k3 + k4)
  x += (h / 6) * (b.k1 + 2 * (b.k2 + b.k3) + b.k4);
}

}  // namespace eldyn::simulation::detail
