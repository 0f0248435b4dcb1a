// The Python module eldyn._eldyn: exceptions, the Model and its parts, Data, loading, and the
// kinematics. The dynamics, batches and extras are bound in their own translation units.
#include <fstream>
#include <sstream>

#include "common.hpp"

namespace eldyn::python {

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

Eigen::Vector3d vector3(const char* name, const py::handle& obj) {
  const Array a = to_array(name, obj);
  check_1d(name, a, 3);
  check_vector(name, as_vector(a), 3);
  return as_vector(a);
}

void put_christoffel(const Data& data, double* c) {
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

namespace {

// the text of a file (empty when it cannot be read: the loader has reported that already)
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "urdf", "mjcf", "dh_yaml" or "unknown"
std::string format_name(ModelFormat f) {
  switch (f) {
    case ModelFormat::urdf:
      return "urdf";
    case ModelFormat::mjcf:
      return "mjcf";
    case ModelFormat::dh_yaml:
      return "dh_yaml";
    default:
      return "unknown";
  }
}

// a URDF-only option given for another format
void refuse_option(const py::dict& o, const char* key, const std::string& format) {
  if (o.contains(key) && !o[key].is_none())
    throw ArgumentError(std::string(key) + ": a URDF option (the model is " + format + ")");
}

// the loader options of a Python call (keys checked by eldyn.load) as the C++ structs
LoadOptions load_options(const py::dict& o, const std::string& format) {
  LoadOptions opt;
  const auto get = [&](const char* key) {
    return o.contains(key) ? o[key] : py::object(py::none());
  };
  if (!get("allow_nonphysical_inertia").is_none())
    opt.build.allow_nonphysical_inertia = get("allow_nonphysical_inertia").cast<bool>();
  if (!get("ignore_friction").is_none())
    opt.build.ignore_friction = get("ignore_friction").cast<bool>();
  if (format != "urdf") {
    refuse_option(o, "root", format);
    refuse_option(o, "tips", format);
  }
  if (!get("root").is_none()) opt.urdf.root = get("root").cast<std::string>();
  if (!get("tips").is_none()) opt.urdf.tips = get("tips").cast<std::vector<std::string>>();
  if (!get("locked_joints").is_none()) {
    opt.urdf.locked_joints = get("locked_joints").cast<std::map<std::string, double>>();
    opt.mjcf.locked_joints = opt.urdf.locked_joints;
  }
  if (format == "dh_yaml" && !opt.urdf.locked_joints.empty())
    throw ArgumentError("locked_joints: a URDF and MJCF option (the model is a DH table)");
  if (!get("gravity").is_none()) opt.urdf.gravity = vector3("gravity", get("gravity"));
  opt.urdf.build = opt.mjcf.build = opt.build;
  return opt;
}

// DH-only options
DhOptions dh_options(const py::dict& o, const LoadOptions& opt) {
  DhOptions dh;
  dh.build = opt.build;
  if (o.contains("include_rotor_inertia") && !o["include_rotor_inertia"].is_none())
    dh.include_rotor_inertia = o["include_rotor_inertia"].cast<bool>();
  if (o.contains("include_friction") && !o["include_friction"].is_none())
    dh.include_friction = o["include_friction"].cast<bool>();
  return dh;
}

// a DH-only option given for another format
void refuse_dh_options(const py::dict& o, const std::string& format) {
  for (const char* key : {"include_rotor_inertia", "include_friction"})
    if (o.contains(key) && !o[key].is_none())
      throw ArgumentError(std::string(key) + ": a DH option (the model is " + format + ")");
}

// the model from text in a format; gravity applied to formats whose loader has no option for it
Model load_text(const std::string& text, const std::string& format, const std::string& source,
                const py::dict& o) {
  const LoadOptions opt = load_options(o, format);
  if (format == "urdf") {
    refuse_dh_options(o, format);
    return load_urdf_string(text, opt.urdf, source);
  }
  Model m = [&] {
    if (format == "dh_yaml") return load_dh_yaml_string(text, dh_options(o, opt), source);
    if (format == "mjcf") {
      refuse_dh_options(o, format);
      return load_mjcf_string(text, opt.mjcf, source);
    }
    throw ArgumentError("format: expected 'urdf', 'mjcf' or 'dh_yaml', got '" + format + "'");
  }();
  if (o.contains("gravity") && !o["gravity"].is_none()) return m.with_gravity(opt.urdf.gravity);
  return m;
}

// the model of a file (the C++ file loaders, so that messages and includes are theirs), with its
// text for pickling
PyModel load_file(const std::string& path, const py::dict& o) {
  const std::string format = format_name(model_format(path));
  if (format == "unknown") load_model(path);  // throws the loader's ModelError
  const LoadOptions opt = load_options(o, format);
  Model m = [&] {
    if (format == "dh_yaml") return load_dh_yaml(path, dh_options(o, opt));
    refuse_dh_options(o, format);
    return load_model(path, opt);
  }();
  if (format != "urdf" && o.contains("gravity") && !o["gravity"].is_none())
    m = m.with_gravity(opt.urdf.gravity);
  return PyModel(std::move(m), format, read_text(path), o);
}

// the index of a frame given by index or name
int frame_arg(const Model& m, const py::handle& frame) {
  if (py::isinstance<py::str>(frame)) return m.frame_index(frame.cast<std::string>());
  const int f = frame.cast<int>();
  check_index("frame", f, static_cast<long>(m.frames().size()));
  return f;
}

// the index of a body given by index or name
int body_arg(const Model& m, const py::handle& body) {
  if (py::isinstance<py::str>(body)) {
    const std::string name = body.cast<std::string>();
    for (int b = 0; b < m.num_bodies(); ++b)
      if (m.body(b).name == name) return b;
    throw ArgumentError("body: no moving body named '" + name + "'");
  }
  const int b = body.cast<int>();
  check_index("body", b, m.num_bodies());
  return b;
}

ReferenceFrame reference_arg(const std::string& name) {
  if (name == "local_world_aligned") return ReferenceFrame::local_world_aligned;
  if (name == "local") return ReferenceFrame::local;
  if (name == "world") return ReferenceFrame::world;
  throw ArgumentError("reference: expected 'local_world_aligned', 'local' or 'world', got '" +
                      name + "'");
}

// a per-joint quantity of the coordinates as an (n,) array
template <typename F>
py::array_t<double> per_joint(const Model& m, F f) {
  Eigen::VectorXd v(m.n());
  for (int i = 0; i < m.n(); ++i) v[i] = f(m.coordinate_joint(i));
  return to_numpy(v);
}

// the exceptions: eldyn's C++ exceptions as Python classes with the C++ message
void bind_exceptions(py::module_& m) {
  static py::exception<ModelError> model_error(m, "ModelError", PyExc_ValueError);
  static py::exception<ArgumentError> argument_error(m, "ArgumentError", PyExc_ValueError);
  static py::exception<NumericalError> numerical_error(m, "NumericalError", PyExc_ArithmeticError);
  static py::exception<ResourceError> resource_error(m, "ResourceError", PyExc_MemoryError);
  model_error.doc() = "A model could not be built: '<source>: <element>: <what is wrong>'.";
  argument_error.doc() = "A bad argument: '<argument>: <what is wrong>' (expected and got).";
  numerical_error.doc() = "Valid inputs without a valid result (M(q) not positive definite).";
  resource_error.doc() = "A buffer the machine's memory cannot hold, refused before allocating.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      PyErr_SetString(model_error.ptr(), e.what());
    } catch (const ArgumentError& e) {
      PyErr_SetString(argument_error.ptr(), e.what());
    } catch (const NumericalError& e) {
      PyErr_SetString(numerical_error.ptr(), e.what());
    } catch (const ResourceError& e) {
      PyErr_SetString(resource_error.ptr(), e.what());
    }
  });
}

// Body, Frame, JointLimits, Friction, RigidInertia, ExternalWrench: read-only records
void bind_records(py::module_& m) {
  py::class_<JointLimits>(m, "JointLimits", "Joint limits as the source gives them (not enforced).")
      .def_readonly("has_position", &JointLimits::has_position, "False for continuous joints")
      .def_readonly("lower", &JointLimits::lower, "rad or m")
      .def_readonly("upper", &JointLimits::upper, "rad or m")
      .def_readonly("velocity", &JointLimits::velocity, "rad/s or m/s")
      .def_readonly("effort", &JointLimits::effort, "N m or N");
  py::class_<Friction>(m, "Friction", "tau_f(qd) = viscous qd + coulomb(qd) + offset.")
      .def_readonly("viscous", &Friction::viscous, "N m s/rad (N s/m)")
      .def_readonly("coulomb_pos", &Friction::coulomb_pos, "N m (N), for qd > 0")
      .def_readonly("coulomb_neg", &Friction::coulomb_neg, "N m (N), for qd < 0, signed")
      .def_readonly("offset", &Friction::offset, "N m (N)");
  py::class_<RigidInertia>(m, "RigidInertia", "Mass, centre of mass and inertia in a frame.")
      .def_readonly("mass", &RigidInertia::mass, "kg")
      .def_property_readonly(
          "com", [](const RigidInertia& r) { return to_numpy(r.com); }, "(3,) m, in the body frame")
      .def_property_readonly(
          "inertia", [](const RigidInertia& r) { return to_numpy_matrix(r.inertia); },
          "(3, 3) kg m^2, about the centre of mass, body axes");
  py::class_<Body>(m, "Body", "One moving body and the joint that moves it.")
      .def_readonly("name", &Body::name, "link name")
      .def_readonly("joint_name", &Body::joint_name)
      .def_readonly("parent", &Body::parent, "index of the parent body, -1 for the root")
      .def_property_readonly(
          "joint_type", [](const Body& b) { return std::string(to_string(b.joint_type)); },
          "'revolute' or 'prismatic'")
      .def_property_readonly(
          "placement", [](const Body& b) { return pose_to_numpy(b.placement); },
          "(4, 4) body frame in the parent frame at q = 0")
      .def_property_readonly(
          "axis", [](const Body& b) { return to_numpy(b.axis); },
          "(3,) unit joint axis, body frame")
      .def_readonly("inertia", &Body::inertia)
      .def_readonly("rotor_inertia", &Body::rotor_inertia, "G^2 Jm added to M_ii, kg m^2 (kg)")
      .def_readonly("friction", &Body::friction)
      .def_readonly("limits", &Body::limits);
  py::class_<Frame>(m, "Frame", "A named frame rigidly attached to a body (-1: the root).")
      .def_readonly("name", &Frame::name)
      .def_readonly("body", &Frame::body)
      .def_property_readonly(
          "pose", [](const Frame& f) { return pose_to_numpy(f.pose); },
          "(4, 4) pose in the body frame");
  py::class_<ExternalWrench>(m, "ExternalWrench",
                             "A wrench on a body: force (N) and moment (N m) in the root frame, "
                             "acting at `point` (m, body frame).")
      .def(py::init([](int body, const py::object& point, const py::object& force,
                       const py::object& moment) {
             ExternalWrench w;
             w.body = body;
             w.point = vector3("point", point);
             w.force = vector3("force", force);
             w.moment = vector3("moment", moment);
             return w;
           }),
           py::arg("body"), py::arg("point") = py::make_tuple(0, 0, 0),
           py::arg("force") = py::make_tuple(0, 0, 0), py::arg("moment") = py::make_tuple(0, 0, 0))
      .def_readonly("body", &ExternalWrench::body)
      .def_property_readonly("point", [](const ExternalWrench& w) { return to_numpy(w.point); })
      .def_property_readonly("force", [](const ExternalWrench& w) { return to_numpy(w.force); })
      .def_property_readonly("moment", [](const ExternalWrench& w) { return to_numpy(w.moment); });
}

// the Model: its structure, names, limits, friction, gravity, and how it pickles
void bind_model(py::module_& m) {
  py::class_<PyModel, std::shared_ptr<PyModel>>(
      m, "Model",
      "An immutable robot model (eldyn.load). Shareable across threads; picklable by its source "
      "text and loader options.")
      .def_property_readonly(
          "n", [](const PyModel& p) { return p.model.n(); }, "number of coordinates (size of q)")
      .def_property_readonly(
          "num_bodies", [](const PyModel& p) { return p.model.num_bodies(); },
          "number of moving bodies (n unless some joints mimic others)")
      .def_property_readonly("name", [](const PyModel& p) { return p.model.name(); })
      .def_property_readonly(
          "source", [](const PyModel& p) { return p.model.source(); },
          "the file it was loaded from")
      .def_property_readonly(
          "convention", [](const PyModel& p) { return p.model.convention(); },
          "'URDF', 'MJCF', 'standard DH', 'modified DH' or 'code'")
      .def_property_readonly(
          "format", [](const PyModel& p) { return p.format; }, "'urdf', 'mjcf' or 'dh_yaml'")
      .def_property_readonly(
          "options", [](const PyModel& p) { return py::dict(p.options.attr("copy")()); },
          "the loader options it was loaded with")
      .def_property_readonly(
          "text", [](const PyModel& p) { return py::bytes(p.text); },
          "the source text (what pickling sends)")
      .def_property_readonly(
          "gravity", [](const PyModel& p) { return to_numpy(p.model.gravity()); },
          "(3,) g0 in the root frame, m/s^2")
      .def_property_readonly("root_name", [](const PyModel& p) { return p.model.root_name(); })
      .def_property_readonly(
          "joint_names", [](const PyModel& p) { return p.model.joint_names(); },
          "the coordinates' joint names, in q order (n)")
      .def_property_readonly(
          "link_names",
          [](const PyModel& p) {
            std::vector<std::string> names;
            for (const Body& b : p.model.bodies()) names.push_back(b.name);
            return names;
          },
          "the moving bodies' link names, in body order (num_bodies)")
      .def_property_readonly(
          "frame_names",
          [](const PyModel& p) {
            std::vector<std::string> names;
            for (const Frame& f : p.model.frames()) names.push_back(f.name);
            return names;
          },
          "every named frame, in frame order")
      .def_property_readonly(
          "joint_types",
          [](const PyModel& p) {
            std::vector<std::string> t;
            for (int i = 0; i < p.model.n(); ++i)
              t.push_back(to_string(p.model.coordinate_joint(i).joint_type));
            return t;
          },
          "'revolute' or 'prismatic' per coordinate (n)")
      .def_property_readonly(
          "bodies", [](const PyModel& p) { return p.model.bodies(); },
          "every moving body (Body), in depth-first order")
      .def_property_readonly("frames", [](const PyModel& p) { return p.model.frames(); })
      .def_property_readonly(
          "parents",
          [](const PyModel& p) {
            std::vector<int> v;
            for (const Body& b : p.model.bodies()) v.push_back(b.parent);
            return v;
          },
          "parent body of each body, -1 for the root (num_bodies)")
      .def_property_readonly(
          "lower_limits",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.limits.lower; });
          },
          "(n,) rad or m, -inf without a limit")
      .def_property_readonly(
          "upper_limits",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.limits.upper; });
          },
          "(n,) rad or m, inf without a limit")
      .def_property_readonly(
          "velocity_limits",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.limits.velocity; });
          },
          "(n,) rad/s or m/s")
      .def_property_readonly(
          "effort_limits",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.limits.effort; });
          },
          "(n,) N m or N")
      .def_property_readonly(
          "viscous_friction",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.friction.viscous; });
          },
          "(n,) N m s/rad")
      .def_property_readonly(
          "coulomb_friction_pos",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.friction.coulomb_pos; });
          },
          "(n,) N m, for qd > 0")
      .def_property_readonly(
          "coulomb_friction_neg",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.friction.coulomb_neg; });
          },
          "(n,) N m, for qd < 0 (signed)")
      .def_property_readonly(
          "friction_offset",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.friction.offset; });
          },
          "(n,) N m")
      .def_property_readonly(
          "rotor_inertia",
          [](const PyModel& p) {
            return per_joint(p.model, [](const Body& b) { return b.rotor_inertia; });
          },
          "(n,) kg m^2, added to the diagonal of M")
      .def_property_readonly(
          "masses",
          [](const PyModel& p) {
            Eigen::VectorXd v(p.model.num_bodies());
            for (int b = 0; b < p.model.num_bodies(); ++b) v[b] = p.model.body(b).inertia.mass;
            return to_numpy(v);
          },
          "(num_bodies,) kg, welded links lumped")
      .def_property_readonly("warnings", [](const PyModel& p) { return p.model.warnings(); })
      .def_property_readonly("has_mimic_joints",
                             [](const PyModel& p) { return p.model.has_mimic_joints(); })
      .def_property_readonly(
          "tip_frames",
          [](const PyModel& p) {
            std::vector<std::string> names;
            for (int f : tip_frames(p.model))
              names.push_back(p.model.frames()[static_cast<size_t>(f)].name);
            return names;
          },
          "the end effectors' frame names")
      .def(
          "frame_index",
          [](const PyModel& p, const std::string& name) { return p.model.frame_index(name); },
          py::arg("name"), "Index of the frame named `name` (ArgumentError when absent).")
      .def(
          "joint_index",
          [](const PyModel& p, const std::string& name) { return p.model.joint_index(name); },
          py::arg("name"), "Index in q of the joint named `name` (ArgumentError when absent).")
      .def(
          "with_gravity",
          [](const PyModel& p, const py::object& g) {
            py::dict o = p.options.attr("copy")();  // the model's own options stay as they are
            const Eigen::Vector3d g0 = vector3("gravity", g);
            o["gravity"] = std::vector<double>{g0[0], g0[1], g0[2]};
            return std::make_shared<PyModel>(p.model.with_gravity(g0), p.format, p.text, o);
          },
          py::arg("gravity"), "A copy with gravity g0 (3,) m/s^2 in the root frame.")
      .def("__repr__",
           [](const PyModel& p) {
             return "<eldyn.Model '" + p.model.name() + "': " + std::to_string(p.model.n()) +
                    " joints, " + p.model.convention() + ", from '" + p.model.source() + "'>";
           })
      .def(
          "_state",
          [](const PyModel& p) {
            return py::make_tuple(p.format, py::bytes(p.text), p.model.source(), p.options);
          },
          "(format, text, source, options): what rebuilds this model (pickling)");
}

// Data: a workspace for one model and its copies
void bind_data(py::module_& m) {
  py::class_<PyData>(
      m, "Data",
      "A workspace for one model (and its copies): pass it as `data=` to keep your own "
      "(e.g. one per thread). Without it a call uses the model's own workspace.")
      .def(py::init<const PyModel&>(), py::arg("model"))
      .def_property_readonly("n", [](const PyData& d) { return d.data.n; })
      .def(
          "reserve_all", [](PyData& d) { d.data.reserve_all(); },
          "Makes the n^3 tensors and M^-1's buffers now: later calls allocate nothing.");
}

// loading: files by format, text in a named format
void bind_loading(py::module_& m) {
  m.def(
      "_load",
      [](const std::string& path, const py::dict& o) {
        return std::make_shared<PyModel>(load_file(path, o));
      },
      py::arg("path"), py::arg("options"));
  m.def(
      "_load_string",
      [](const py::bytes& text, const std::string& format, const std::string& source,
         const py::dict& o) {
        const std::string t = text;
        return std::make_shared<PyModel>(load_text(t, format, source, o), format, t, o);
      },
      py::arg("text"), py::arg("format"), py::arg("source"), py::arg("options"));
  m.def(
      "model_format", [](const std::string& path) { return format_name(model_format(path)); },
      py::arg("path"), "'urdf', 'mjcf', 'dh_yaml' or 'unknown': the format of a file.");
  m.def("mjcf_supported", &mjcf_supported, "True when this build reads MJCF (MuJoCo).");
  m.def("kernel_variant", &kernel_variant,
        "The kernel variant this process runs ('x86-64-v4', ...).");
  m.def("kernel_variants", &kernel_variants, "Every kernel variant compiled into the library.");
}

// the kinematics: poses, COM positions and Jacobians, frame and point Jacobians and derivatives
void bind_kinematics(py::module_& m) {
  const auto data_arg = py::arg("data") = py::none();
  m.def(
      "frame_pose",
      [](PyModel& p, const py::object& q, const py::object& frame, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        return pose_to_numpy(
            frame_pose(p.model, workspace(p, data), qa.map, frame_arg(p.model, frame)));
      },
      py::arg("model"), py::arg("q"), py::arg("frame"), data_arg,
      "(4, 4) pose of a frame (index or name) in the root frame at q (n,); m.");
  m.def(
      "frame_poses",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        const py::ssize_t nf = static_cast<py::ssize_t>(p.model.frames().size());
        py::array_t<double> out({nf, py::ssize_t{4}, py::ssize_t{4}});
        using M4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
        forward_kinematics(p.model, d, qa.map);
        for (py::ssize_t f = 0; f < nf; ++f)
          Eigen::Map<M4>(out.mutable_data() + 16 * f) =
              frame_pose(p.model, d, qa.map, static_cast<int>(f)).matrix();
        return out;
      },
      py::arg("model"), py::arg("q"), data_arg,
      "(F, 4, 4) poses of every frame (model.frame_names order) at q (n,).");
  m.def(
      "body_poses",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        forward_kinematics(p.model, d, qa.map);
        const py::ssize_t nb = p.model.num_bodies();
        py::array_t<double> out({nb, py::ssize_t{4}, py::ssize_t{4}});
        using M4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
        for (py::ssize_t b = 0; b < nb; ++b)
          Eigen::Map<M4>(out.mutable_data() + 16 * b) = d.X_world[static_cast<size_t>(b)].matrix();
        return out;
      },
      py::arg("model"), py::arg("q"), data_arg,
      "(num_bodies, 4, 4) pose of every body (joint) frame in the root frame at q (n,).");
  m.def(
      "com_positions",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        forward_kinematics(p.model, d, qa.map);
        const py::ssize_t nb = p.model.num_bodies();
        py::array_t<double> out({nb, py::ssize_t{3}});
        for (py::ssize_t b = 0; b < nb; ++b)
          Eigen::Map<Eigen::Vector3d>(out.mutable_data() + 3 * b) =
              d.com_world[static_cast<size_t>(b)];
        return out;
      },
      py::arg("model"), py::arg("q"), data_arg,
      "(num_bodies, 3) centre of mass p_c,i of every body in the root frame at q (n,); m.");
  m.def(
      "com_jacobians",
      [](PyModel& p, const py::object& q, const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Data& d = workspace(p, data);
        com_jacobians(p.model, d, qa.map);
        const py::ssize_t nb = p.model.num_bodies(), n = p.model.n();
        py::array_t<double> jv({nb, py::ssize_t{3}, n}), jw({nb, py::ssize_t{3}, n});
        using RowMajor = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
        for (py::ssize_t b = 0; b < nb; ++b) {
          Eigen::Map<RowMajor>(jv.mutable_data() + 3 * n * b, 3, n) = d.Jv[static_cast<size_t>(b)];
          Eigen::Map<RowMajor>(jw.mutable_data() + 3 * n * b, 3, n) = d.Jw[static_cast<size_t>(b)];
        }
        return py::make_tuple(jv, jw);
      },
      py::arg("model"), py::arg("q"), data_arg,
      "(Jv, Jw), each (num_bodies, 3, n): v_c,i = Jv[i] qd (m/s), w_i = Jw[i] qd (rad/s) at q "
      "(n,).");
  m.def(
      "frame_jacobian",
      [](PyModel& p, const py::object& q, const py::object& frame, const std::string& reference,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Matrix6X J(6, p.model.n());
        frame_jacobian(p.model, workspace(p, data), qa.map, frame_arg(p.model, frame), J,
                       reference_arg(reference));
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("frame"),
      py::arg("reference") = "local_world_aligned", data_arg,
      "(6, n) geometric Jacobian [J_v; J_w] of a frame (index or name) at q (n,): "
      "reference 'local_world_aligned' (origin velocity, root axes), 'local' (frame axes) or "
      "'world' (spatial velocity at the root origin).");
  m.def(
      "frame_jacobian_dot",
      [](PyModel& p, const py::object& q, const py::object& qd, const py::object& frame,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        Data& d = workspace(p, data);
        const int f = frame_arg(p.model, frame);
        Matrix6X J = Matrix6X::Zero(6, p.model.n());
        const int body = p.model.frames()[static_cast<size_t>(f)].body;
        if (body >= 0) {
          const Eigen::Vector3d o = frame_pose(p.model, d, qa.map, f).translation();
          point_jacobian_dot(p.model, d, qa.map, qda.map, body, o, J);
        } else {
          check_vector("q", qa.map, p.model.n());
          check_vector("qd", qda.map, p.model.n());
        }
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("frame"), data_arg,
      "(6, n) time derivative of frame_jacobian (local_world_aligned) at q, qd (n,).");
  m.def(
      "point_jacobian",
      [](PyModel& p, const py::object& q, const py::object& body, const py::object& point,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Matrix6X J(6, p.model.n());
        point_jacobian(p.model, workspace(p, data), qa.map, body_arg(p.model, body),
                       vector3("point", point), J);
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("body"), py::arg("point"), data_arg,
      "(6, n) geometric Jacobian of the point `point` (3,) (m, root frame, at q) fixed to "
      "`body` (index or link name), textbook path.");
  m.def(
      "point_jacobian_derivative",
      [](PyModel& p, const py::object& q, const py::object& body, const py::object& point, int k,
         const py::object& data) {
        const VectorArg qa("q", q, p.model.n());
        Matrix6X J(6, p.model.n());
        point_jacobian_derivative(p.model, workspace(p, data), qa.map, body_arg(p.model, body),
                                  vector3("point", point), k, J);
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("body"), py::arg("point"), py::arg("k"), data_arg,
      "(6, n) dJ/dq_k of point_jacobian, analytically.");
  m.def(
      "point_jacobian_dot",
      [](PyModel& p, const py::object& q, const py::object& qd, const py::object& body,
         const py::object& point, const py::object& data) {
        const VectorArg qa("q", q, p.model.n()), qda("qd", qd, p.model.n());
        Matrix6X J(6, p.model.n());
        point_jacobian_dot(p.model, workspace(p, data), qa.map, qda.map, body_arg(p.model, body),
                           vector3("point", point), J);
        return to_numpy_matrix(J);
      },
      py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("body"), py::arg("point"), data_arg,
      "(6, n) Jdot = sum_k dJ/dq_k qd_k of point_jacobian at q, qd (n,).");
  m.def(
      "friction_torque",
      [](PyModel& p, const py::object& qd) {
        const VectorArg qda("qd", qd, p.model.n());
        Eigen::VectorXd tau_f(p.model.n());
        friction_torque(p.model, qda.map, tau_f);
        return to_numpy(tau_f);
      },
      py::arg("model"), py::arg("qd"),
      "(n,) friction torque tau_f(qd) = b qd + coulomb(qd) + offset, N m (N).");
}

}  // namespace

}  // namespace eldyn::python

PYBIND11_MODULE(_eldyn, m) {
  namespace ep = eldyn::python;
  m.doc() = "eldyn: the Euler-Lagrange dynamics of robot manipulators (C++ core).";
  ep::bind_exceptions(m);
  ep::bind_records(m);
  ep::bind_model(m);
  ep::bind_data(m);
  ep::bind_loading(m);
  ep::bind_kinematics(m);
  ep::bind_dynamics(m);
  ep::bind_batch(m);
  ep::bind_extras(m);
}
