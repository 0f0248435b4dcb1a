// What the translation units of the Python module share: the Python-side Model (a Model, the
// recipe that rebuilds it for pickling, and a workspace for calls without a Data), argument
// conversion from any float64-convertible array-like, results as NumPy arrays, and the binding
// function of each part of the module (one translation unit each, module.cpp calls them).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <eldyn/eldyn.hpp>
#include <memory>
#include <string>
#include <vector>

namespace eldyn::python {

namespace py = pybind11;

/// A C-contiguous float64 array, converted from any array-like when needed.
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The Python Model: an immutable eldyn::Model, how it was loaded (format, text, source,
/// options: what pickling sends) and the workspace of calls made without a Data (used with the
/// GIL held only).
struct PyModel {
  PyModel(Model m, std::string format, std::string text, py::dict options)
      : model(std::move(m)),
        data(model),
        format(std::move(format)),
        text(std::move(text)),
        options(std::move(options)) {}
  Model model;
  Data data;
  std::string format;  ///< "urdf", "mjcf", "dh_yaml"; "" when the model cannot be rebuilt
  std::string text;    ///< the source text
  py::dict options;    ///< the loader options
};

/// The Python Data: a workspace for one model (and its copies).
struct PyData {
  explicit PyData(const PyModel& m) : data(m.model) {}
  Data data;
};

/// The workspace of a call: the user's Data, or the model's own when `data` is None.
Data& workspace(PyModel& m, const py::object& data);

/// `obj` as a float64 array; TypeError naming the argument when it is not numbers.
Array to_array(const char* name, const py::handle& obj);

/// The shape of an array as Python prints it: "(7,)", "(2, 3)".
std::string shape_string(const py::array& a);

/// Throws ArgumentError unless `a` is 1-D: "q: expected a 1-D array of 7 values, got shape
/// (7, 1)". Its length is checked by the C++ function it goes to (check_vector).
void check_1d(const char* name, const Array& a, long n);

/// A vector argument: converted, checked 1-D, kept alive with its Eigen view (no copy). Its
/// length and values are checked by the C++ function it goes to.
struct VectorArg {
  VectorArg(const char* name, const py::handle& obj, long n)
      : array(to_array(name, obj)), map(checked(name, array, n)) {}
  static Eigen::Map<const Eigen::VectorXd> checked(const char* name, const Array& a, long n) {
    check_1d(name, a, n);
    return {a.data(), a.shape(0)};
  }
  Array array;
  Eigen::Map<const Eigen::VectorXd> map;
};

/// An (n,) vector argument, copied: ArgumentError unless it has n finite values.
Eigen::VectorXd vec(const char* name, const py::object& obj, long n);

/// A 3-vector argument (a point, a force): ArgumentError unless it has 3 finite values.
Eigen::Vector3d vector3(const char* name, const py::handle& obj);

/// v as a new (n,) array.
py::array_t<double> to_numpy(const Eigen::VectorXd& v);

/// m as a new (rows, cols) row-major array.
template <typename Derived>
py::array_t<double> to_numpy_matrix(const Eigen::MatrixBase<Derived>& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::Map<RowMajor>(out.mutable_data(), m.rows(), m.cols()) = m;
  return out;
}

/// A pose as its (4, 4) homogeneous matrix; and back (ArgumentError naming `name` on another
/// shape).
py::array_t<double> pose_to_numpy(const Pose& X);
Pose pose_arg(const char* name, const py::object& obj);

/// out[(i n + j) n + k] = c_ijk (n^3 doubles) from data.christoffel[k](i, j).
void put_christoffel(const Data& data, double* out);

/// c[i, j, k] = c_ijk (n, n, n) from data.christoffel[k](i, j).
py::array_t<double> christoffel_to_numpy(const Data& data);

/// dM[k, i, j] = dM_ij / dq_k (n, n, n) from data.dM.
py::array_t<double> tensor_to_numpy(const std::vector<Eigen::MatrixXd>& t);

/// The external wrenches of a call: None or a sequence of ExternalWrench.
std::vector<ExternalWrench> wrenches(const py::object& obj);

// the parts of the module, one per translation unit; each takes the module eldyn._eldyn and
// adds its functions there or in its submodule
/// The index of a frame given by index or name.
int frame_arg(const Model& m, const py::handle& frame);
/// 'local_world_aligned', 'local' or 'world' (the library has the enum and no parser).
ReferenceFrame reference_arg(const std::string& name);

void bind_model(py::module_& m);           // model.cpp: exceptions, records, Model, Data
void bind_io(py::module_& m);              // io.cpp: loading, formats, what this build supports
void bind_kinematics(py::module_& m);      // kinematics.cpp: poses, Jacobians, friction torque
void bind_task_space(py::module_& m);      // task_space.cpp: eldyn.task_space, task_space_inertia
void bind_parameters(py::module_& m);      // parameters.cpp: pi, its names and selections
void bind_identification(py::module_& m);  // identification.cpp: eldyn.identify's core
void bind_recursive(py::module_& m);       // recursive.cpp: eldyn.recursive
void bind_lagrange(py::module_& m);        // lagrange.cpp: eldyn.lagrange
void bind_batch(py::module_& m);           // batch.cpp: eldyn.batch (thread pool)
void bind_control(py::module_& m);         // control.cpp: eldyn.control
void bind_task_control(py::module_& m);    // task_control.cpp: its task-space controllers
void bind_simulation(py::module_& m);      // simulation.cpp: eldyn.simulate
void bind_builder(py::module_& m);         // builder.cpp: eldyn.ModelBuilder
void bind_identities(py::module_& m);      // identities.cpp: eldyn.identities
void bind_symbolic(py::module_& m);        // symbolic.cpp: eldyn.symbolic, eldyn.has_symbolic

}  // namespace eldyn::python
