// The Python module eldyn._eldyn: each part bound by its own translation unit (common.hpp), in
// the order that registers every type before the functions that take it.
#include "common.hpp"

#ifdef ELDYN_HAVE_VIEW
namespace eldyn::python {
void bind_view(py::module_& m);  // view.cpp: eldyn.view's page (built with the tool)
}
#endif

PYBIND11_MODULE(_eldyn, m) {
  namespace ep = eldyn::python;
  m.doc() = "eldyn: the Euler-Lagrange dynamics of robot manipulators (C++ core).";
  ep::bind_model(m);
  ep::bind_io(m);
  ep::bind_kinematics(m);
  ep::bind_task_space(m);
  ep::bind_parameters(m);
  ep::bind_identification(m);
  ep::bind_recursive(m);
  ep::bind_lagrange(m);
  ep::bind_batch(m);
  ep::bind_control(m);
  ep::bind_simulation(m);
  ep::bind_builder(m);
  ep::bind_identities(m);
  ep::bind_symbolic(m);
#ifdef ELDYN_HAVE_VIEW
  ep::bind_view(m);
#endif
}
