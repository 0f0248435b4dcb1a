// The helpers every part of the module shares (common.hpp): the workspace of a call, arguments
// from array-likes, results as NumPy arrays, external wrenches.
#include "common.hpp"

#include <cstring>

namespace eldyn::python {

Data& workspace(PyModel& m, const py::object& data) {
  if (data.is_none()) return m.data;
  return data.cast<PyData&>().data;
}

Array to_array(const char* name, const py::handle& obj) {
  if (Array::check_(obj)) return py::reinterpret_borrow<Array>(obj);  // already float64, C order
  Array a = Array::ensure(obj);
  if (!a) {
    throw py::type_error(std::string(name) + ": expected an array of numbers, got " +
                         std::string(py::str(py::type::of(obj).attr("__name__"))));
  }
  return a;
}

std::string shape_string(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

void check_1d(const char* name, const Array& a, long n) {
  if (a.ndim() == 1) [[likely]]
    return;
  throw ArgumentError(std::string(name) + ": expected a 1-D array of " + std::to_string(n) +
                      " values, got shape " + shape_string(a));
}

Eigen::VectorXd vec(const char* name, const py::object& obj, long n) {
  const VectorArg a(name, obj, n);
  check_vector(name, a.map, n);
  return a.map;
}

Eigen::Vector3d vector3(const char* name, const py::handle& obj) {
  const VectorArg a(name, obj, 3);
  check_vector(name, a.map, 3);
  return a.map;
}

py::array_t<double> to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  std::memcpy(out.mutable_data(), v.data(), sizeof(double) * static_cast<size_t>(v.size()));
  return out;
}

Pose pose_arg(const char* name, const py::object& obj) {
  const Array a = to_array(name, obj);
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw ArgumentError(std::string(name) + ": expected shape (4, 4), got " + shape_string(a));
  const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> m(a.data());
  Pose X = Pose::Identity();
  X.linear() = m.topLeftCorner<3, 3>();
  X.translation() = m.topRightCorner<3, 1>();
  return X;
}

py::array_t<double> pose_to_numpy(const Pose& X) {
  return to_numpy_matrix(X.matrix());
}

void put_christoffel(const Data& data, double* c) {
  // c_ijk at (i, j, k) of a row-major (n, n, n) block, from the k-th matrix of Data
  const py::ssize_t n = data.n;
  for (py::ssize_t k = 0; k < n; ++k) {
    const Eigen::MatrixXd& ck = data.christoffel[static_cast<size_t>(k)];
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t j = 0; j < n; ++j) c[(i * n + j) * n + k] = ck(i, j);
  }
}

py::array_t<double> christoffel_to_numpy(const Data& data) {
  const py::ssize_t n = data.n;
  py::array_t<double> out({n, n, n});
  put_christoffel(data, out.mutable_data());
  return out;
}

py::array_t<double> tensor_to_numpy(const std::vector<Eigen::MatrixXd>& t) {
  // matrix k of the tensor as the row-major (n, n) block k
  const py::ssize_t n = static_cast<py::ssize_t>(t.size());
  py::array_t<double> out({n, n, n});
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (py::ssize_t k = 0; k < n; ++k)
    Eigen::Map<RowMajor>(out.mutable_data() + k * n * n, n, n) = t[static_cast<size_t>(k)];
  return out;
}

std::vector<ExternalWrench> wrenches(const py::object& obj) {
  if (obj.is_none()) return {};
  return obj.cast<std::vector<ExternalWrench>>();
}

// the index of a frame given by index or name
int frame_arg(const Model& m, const py::handle& frame) {
  if (py::isinstance<py::str>(frame)) return m.frame_index(frame.cast<std::string>());
  const int f = frame.cast<int>();
  check_index("frame", f, static_cast<long>(m.frames().size()));
  return f;
}

// 'local_world_aligned', 'local' or 'world' (the library has the enum and no parser)
ReferenceFrame reference_arg(const std::string& name) {
  if (name == "local_world_aligned") return ReferenceFrame::local_world_aligned;
  if (name == "local") return ReferenceFrame::local;
  if (name == "world") return ReferenceFrame::world;
  throw ArgumentError("reference: expected 'local_world_aligned', 'local' or 'world', got '" +
                      name + "'");
}

}  // namespace eldyn::python
