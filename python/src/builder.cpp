// eldyn.ModelBuilder: a model made in code (include/eldyn/model_builder.hpp), its links and
// frames given as NumPy arrays and numbers.
#include <limits>

#include "common.hpp"

namespace eldyn::python {

namespace {

using BuilderClass = py::class_<ModelBuilder>;
constexpr double kInf = std::numeric_limits<double>::infinity();

// "revolute", "prismatic" or "fixed"
JointKind joint_kind(const std::string& type) {
  if (type == "revolute") return JointKind::revolute;
  if (type == "prismatic") return JointKind::prismatic;
  if (type == "fixed") return JointKind::fixed;
  throw ArgumentError("joint_type: expected 'revolute', 'prismatic' or 'fixed', got '" + type +
                      "'");
}

// a (3, 3) inertia argument
Eigen::Matrix3d inertia_arg(const py::object& inertia) {
  const Array I = to_array("inertia", inertia);
  if (I.ndim() != 2 || I.shape(0) != 3 || I.shape(1) != 3)
    throw ArgumentError("inertia: expected shape (3, 3), got " + shape_string(I));
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(I.data());
}

// ModelBuilder.add_link: the link's joint and inertia from the Python arguments (checked in
// argument order), added to the builder
ModelBuilder& add_link(ModelBuilder& b, const std::string& name, const std::string& parent,
                       const std::string& joint_type, const std::string& joint_name,
                       const py::object& placement, const py::object& axis, double mass,
                       const py::object& com, const py::object& inertia, double rotor_inertia,
                       double viscous, double coulomb_pos, double coulomb_neg,
                       double friction_offset, double lower, double upper, double velocity,
                       double effort, const std::string& mimic, double mimic_multiplier,
                       double mimic_offset, bool allow_nonphysical_inertia) {
  LinkSpec l;
  l.name = name;
  l.parent = parent;
  // the joint: kind, placement at q = 0, axis, motor, friction, limits, mimic
  l.joint.name = joint_name.empty() ? name + "_joint" : joint_name;
  l.joint.type = joint_kind(joint_type);
  if (!placement.is_none()) l.joint.placement = pose_arg("placement", placement);
  l.joint.axis = vector3("axis", axis);
  l.joint.rotor_inertia = rotor_inertia;
  l.joint.friction = {viscous, coulomb_pos, coulomb_neg, friction_offset};
  l.joint.limits.has_position = std::isfinite(lower) || std::isfinite(upper);
  l.joint.limits.lower = lower, l.joint.limits.upper = upper;
  l.joint.limits.velocity = velocity, l.joint.limits.effort = effort;
  l.joint.mimic = mimic;
  l.joint.mimic_multiplier = mimic_multiplier, l.joint.mimic_offset = mimic_offset;
  // the link's inertia about its centre of mass, in the link frame
  l.inertia.mass = mass;
  l.inertia.com = vector3("com", com);
  if (!inertia.is_none()) l.inertia.inertia = inertia_arg(inertia);
  l.allow_nonphysical_inertia = allow_nonphysical_inertia;
  return b.add_link(std::move(l));
}

// add_link and add_frame: the links and massless frames of the tree
void bind_builder_links(BuilderClass& c) {
  c.def("add_link", &add_link, py::arg("name"), py::arg("parent"),
        py::arg("joint_type") = "revolute", py::arg("joint_name") = "",
        py::arg("placement") = py::none(), py::arg("axis") = py::make_tuple(0, 0, 1),
        py::arg("mass") = 0.0, py::arg("com") = py::make_tuple(0, 0, 0),
        py::arg("inertia") = py::none(), py::arg("rotor_inertia") = 0.0, py::arg("viscous") = 0.0,
        py::arg("coulomb_pos") = 0.0, py::arg("coulomb_neg") = 0.0,
        py::arg("friction_offset") = 0.0, py::arg("lower") = -kInf, py::arg("upper") = kInf,
        py::arg("velocity") = kInf, py::arg("effort") = kInf, py::arg("mimic") = "",
        py::arg("mimic_multiplier") = 1.0, py::arg("mimic_offset") = 0.0,
        py::arg("allow_nonphysical_inertia") = false, py::return_value_policy::reference_internal,
        "A link hanging from `parent` (an earlier link or the root) by a joint: joint_type "
        "'revolute', 'prismatic' or 'fixed', placement (4, 4) of the link frame in the parent's "
        "at q = 0 (default identity), axis (3,) in the link frame; mass kg, com (3,) m and "
        "inertia (3, 3) kg m^2 about the com, in the link frame; limits, friction, rotor "
        "inertia and mimic as in URDF.");
  c.def(
      "add_frame",
      [](ModelBuilder& b, const std::string& name, const std::string& parent,
         const py::object& pose) -> ModelBuilder& {
        return b.add_frame(name, parent, pose_arg("pose", pose));
      },
      py::arg("name"), py::arg("parent"), py::arg("pose"),
      py::return_value_policy::reference_internal,
      "A massless frame welded to `parent`, pose (4, 4) in its frame.");
}

}  // namespace

// eldyn.ModelBuilder: the class, its gravity, links and frames, build()
void bind_builder(py::module_& m) {
  BuilderClass c(m, "ModelBuilder",
                 "Builds a Model in code: add_link for each link (its joint and inertia, in the "
                 "link frame), then build(). Such models do not pickle.");
  c.def(py::init<std::string, std::string>(), py::arg("name"), py::arg("root") = "world");
  c.def(
      "set_gravity",
      [](ModelBuilder& b, const py::object& g) -> ModelBuilder& {
        return b.set_gravity(vector3("gravity", g));
      },
      py::arg("gravity"), py::return_value_policy::reference_internal,
      "g0 (3,) m/s^2 in the root frame.");
  bind_builder_links(c);
  c.def(
      "build",
      [](const ModelBuilder& b, bool allow_nonphysical_inertia, bool ignore_friction) {
        BuildOptions o;
        o.allow_nonphysical_inertia = allow_nonphysical_inertia;
        o.ignore_friction = ignore_friction;
        return std::make_shared<PyModel>(b.build(o), "", "", py::dict());
      },
      py::arg("allow_nonphysical_inertia") = false, py::arg("ignore_friction") = false,
      "Validates and builds the Model (ModelError naming the link on a problem).");
}

}  // namespace eldyn::python
