// The task space of eldyn._eldyn (task_space.hpp): eldyn.task_space, the whole operational-space
// model of a frame at (q, qd) as a dict, and eldyn.task_space_inertia, Lambda alone by the O(n)
// recursion; frames by index or name.
#include "common.hpp"

namespace eldyn::python {

namespace {

const auto kData = py::arg("data") = py::none();

// the task of the arguments
TaskFrame task_arg(const Model& m, const py::handle& frame, const std::string& rows,
                   const std::string& reference, double damping) {
  return {frame_arg(m, frame), task_rows_from_string(rows), reference_arg(reference), damping};
}

const char* kTaskDoc =
    "frame (index or name); rows 'all' ([v; w], m = 6), 'position' or 'orientation' (m = 3); "
    "reference as frame_jacobian; damping lambda >= 0: Lambda = (J M^-1 J^T + lambda^2 1)^-1.";

}  // namespace

void bind_task_space(py::module_& m) {
  m.def(
      "task_space",
      [](PyModel& p, const py::object& q, const py::object& qd, const py::object& frame,
         const std::string& rows, const std::string& reference, double damping,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        Data& d = workspace(p, data);
        task_space_dynamics(p.model, d, qa.map, qda.map,
                            task_arg(p.model, frame, rows, reference, damping));
        py::dict out;
        out["Lambda"] = to_numpy_matrix(d.Lambda);
        out["Lambda_inv"] = to_numpy_matrix(d.Lambda_inv);
        out["mu"] = to_numpy_matrix(d.mu);
        out["mu_qd"] = to_numpy(d.mu_qd);
        out["gravity"] = to_numpy(d.task_gravity);
        out["Jbar"] = to_numpy_matrix(d.Jbar);
        out["N"] = to_numpy_matrix(d.N);
        out["J"] = to_numpy_matrix(d.task_J);
        out["Jdot"] = to_numpy_matrix(d.task_Jdot);
        out["smallest_singular_value"] = d.smallest_singular_value;
        return out;
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("frame"), py::arg("rows") = "all",
      py::arg("reference") = "local_world_aligned", py::arg("damping") = 0.0, kData,
      (std::string("The task space of a frame at q, qd (n,): a dict of Lambda (m, m), "
                   "Lambda_inv, mu (m, m), mu_qd (m,), gravity = Jbar^T g (m,), Jbar (n, m), "
                   "N (n, n), J, Jdot (m, n), smallest_singular_value. ") +
       kTaskDoc)
          .c_str());
  m.def(
      "task_space_inertia",
      [](PyModel& p, const py::object& q, const py::object& frame, const std::string& rows,
         const std::string& reference, double damping, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        task_space_inertia(p.model, d, qa.map, task_arg(p.model, frame, rows, reference, damping));
        return to_numpy_matrix(d.Lambda);
      },
      py::arg("model"), py::arg("q"), py::arg("frame"), py::arg("rows") = "all",
      py::arg("reference") = "local_world_aligned", py::arg("damping") = 0.0, kData,
      (std::string("(m, m) Lambda = (J M^-1 J^T)^-1 of a frame at q (n,), by the O(n) "
                   "recursion. ") +
       kTaskDoc)
          .c_str());
}

}  // namespace eldyn::python
