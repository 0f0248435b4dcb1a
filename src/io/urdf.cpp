// URDF loader: urdfdom parses, this file walks the tree depth-first and feeds ModelBuilder.
//
// urdfdom keeps joints in a std::map, so link->child_joints comes in alphabetical order of the
// joint names; the file order of the joints is recovered from the XML (TinyXML, which urdfdom
// itself uses) and the children are sorted by it.
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <eldyn/error.hpp>
#include <eldyn/io/urdf.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "file.hpp"
#include "urdf_mend.hpp"

namespace eldyn {
namespace {

// Collects urdfdom's error messages (console_bridge) while it is installed.
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
  std::vector<std::string> errors;
};

// console_bridge's handler is global: one parse at a time swaps it.
std::mutex parse_mutex;

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += (s.empty() ? "" : "; ") + l;
  return s;
}

// The deepest nesting of XML elements in `xml` (comments, CDATA, declarations and processing
// instructions skipped), counting at most up to `limit` + 1. TinyXML parses recursively: a file
// nested tens of thousands of elements deep would overflow the stack inside it.
int nesting_depth(const std::string& xml, int limit) {
  int depth = 0, deepest = 0;
  for (size_t i = xml.find('<'); i != std::string::npos && deepest <= limit;
       i = xml.find('<', i + 1)) {
    const auto skip_to = [&](const char* end) {
      const size_t e = xml.find(end, i);
      i = e == std::string::npos ? xml.size() - 1 : e;
    };
    if (xml.compare(i, 4, "<!--") == 0) {
      skip_to("-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skip_to("]]>");
    } else if (xml.compare(i, 2, "<?") == 0 || xml.compare(i, 2, "<!") == 0) {
      skip_to(">");
    } else if (xml.compare(i, 2, "</") == 0) {
      --depth;
    } else {
      // an opening tag, unless it closes itself (<link name="a"/>)
      const size_t e = xml.find('>', i);
      if (e == std::string::npos) break;
      if (xml[e - 1] != '/') deepest = std::max(deepest, ++depth);
      i = e;
    }
  }
  return deepest;
}

constexpr int kMaxXmlDepth = 1000;

// Breaks the shared-pointer cycles that a closed loop would leave in urdfdom's model (each link
// of the loop owning the next as a child), which would leak the whole model. structure_problems
// keeps loops from urdfdom; this is the second line of defence.
void break_cycles(const urdf::ModelInterface& m) {
  for (const auto& [name, link] : m.links_) {
    link->child_links.clear();
    link->child_joints.clear();
  }
}

// break_cycles when the model is no longer needed, however the loader leaves
struct CycleBreaker {
  const urdf::ModelInterface& m;
  ~CycleBreaker() { break_cycles(m); }
};

// Every place where the links and joints of <robot> do not form one tree, all at once: a joint
// whose parent is its child, a link that is the child of two joints (a closed loop), links that
// no root reaches (a loop of their own). Read from the XML before urdfdom sees it: urdfdom
// links a loop into shared-pointer cycles and leaks them when it then fails (a second root).
std::vector<std::string> structure_problems(const TiXmlElement* robot) {
  std::vector<std::string> problems;
  if (!robot) return problems;  // urdfdom says what is wrong
  auto attribute = [](const TiXmlElement* e, const char* child, const char* name) {
    const TiXmlElement* c = child ? e->FirstChildElement(child) : e;
    const char* v = c ? c->Attribute(name) : nullptr;
    return std::string(v ? v : "");
  };
  std::vector<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    links.push_back(attribute(l, nullptr, "name"));
  std::map<std::string, std::vector<std::string>> parents;   // link -> joints it is the child of
  std::map<std::string, std::vector<std::string>> children;  // link -> its child links
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const std::string name = attribute(j, nullptr, "name"), parent = attribute(j, "parent", "link"),
                      child = attribute(j, "child", "link");
    if (parent.empty() || child.empty()) continue;  // urdfdom says what is missing
    if (parent == child) {
      problems.push_back("joint '" + name + "': its parent and its child are the same link '" +
                         child + "'");
      continue;
    }
    parents[child].push_back(name);
    children[parent].push_back(child);
  }
  for (const auto& [link, joints] : parents)
    if (joints.size() > 1)
      problems.push_back("link '" + link + "' is the child of " + std::to_string(joints.size()) +
                         " joints ('" + joints[0] + "', '" + joints[1] +
                         "'): a closed kinematic loop (eldyn reads tree-shaped robots)");
  if (!problems.empty()) return problems;
  // reached from the roots (the links that are no joint's child), through child joints
  std::vector<std::string> roots, stack;
  for (const std::string& l : links)
    if (!parents.count(l)) roots.push_back(l);
  std::set<std::string> reached;
  stack = roots;
  while (!stack.empty()) {
    const std::string l = stack.back();
    stack.pop_back();
    if (!reached.insert(l).second) continue;
    for (const std::string& c : children[l]) stack.push_back(c);
  }
  std::string lost;
  for (const std::string& l : links)
    if (!reached.count(l)) lost += (lost.empty() ? "'" : ", '") + l + "'";
  if (!lost.empty())
    problems.push_back("link" + std::string(lost.find(',') == std::string::npos ? " " : "s ") +
                       lost + " not connected to " +
                       (roots.size() == 1 ? "the root link '" + roots[0] + "'" : "a root link") +
                       " (a closed loop of joints)");
  return problems;
}

// urdfdom's model, or ModelError "<source>: not a valid URDF: <urdfdom's errors>". urdfdom
// ignores some failures it logs (a bad <inertial> leaves the link massless), so any logged
// error rejects the file.
urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  std::lock_guard<std::mutex> lock(parse_mutex);
  ErrorCollector collector;
  console_bridge::useOutputHandler(&collector);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    collector.errors.push_back(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model || !collector.errors.empty()) {
    if (model) break_cycles(*model);  // a loop in a file with other errors: no leak either
    std::string what = collector.errors.empty() ? "urdfdom rejected it" : join(collector.errors);
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';  // one line, though urdfdom quotes what it read
    throw ModelError(source + ": not a valid URDF: " + what);
  }
  return model;
}

// The first xacro element below `e` (comments are not elements): "<xacro:if> at line 12", or ""
// when the file holds none. URDF readers ignore such elements; a .urdf that holds them is often
// a xacro file under another name.
std::string first_xacro_element(const TiXmlElement* e) {
  if (!e) return "";
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (c->ValueStr().rfind("xacro:", 0) == 0)
      return "<" + c->ValueStr() + "> at line " + std::to_string(c->Row());
    const std::string inner = first_xacro_element(c);
    if (!inner.empty()) return inner;
  }
  return "";
}

// What a URDF that holds xacro elements should be: read as xacro.
std::string as_xacro_advice(Vocabulary vocabulary) {
  return vocabulary == Vocabulary::command_line ? "name it .xacro, or expand it (eldyn expand FILE)"
                                                : "name it .xacro, or expand it (expand_xacro)";
}

// Position of each <joint> element of <robot> in the file.
std::map<std::string, int> joint_file_order(const TiXmlElement* robot) {
  std::map<std::string, int> order;
  if (!robot) return order;
  int i = 0;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint"))
    if (const char* name = j->Attribute("name")) order.emplace(name, i++);
  return order;
}

// Each <joint> element of <robot>, by name (for eldyn's extension elements).
std::map<std::string, const TiXmlElement*> joint_elements(const TiXmlElement* robot) {
  std::map<std::string, const TiXmlElement*> out;
  if (!robot) return out;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint"))
    if (const char* name = j->Attribute("name")) out.emplace(name, j);
  return out;
}

// The attributes of an extension element, each a finite number, into the fields named alike
// (the ones absent keep their values); an unknown attribute is an error.
void read_attributes(const TiXmlElement& e,
                     const std::vector<std::pair<const char*, double*>>& fields,
                     const std::string& where) {
  for (const TiXmlAttribute* a = e.FirstAttribute(); a; a = a->Next()) {
    std::string valid;
    double* field = nullptr;
    for (const auto& [name, f] : fields) {
      valid += (valid.empty() ? "" : ", ") + std::string(name);
      if (std::string(a->Name()) == name) field = f;
    }
    const std::string element = where + ": <" + e.ValueStr() + ">: ";
    if (!field)
      throw ModelError(element + "unknown attribute '" + a->Name() + "' (valid: " + valid + ")");
    char* end = nullptr;
    const double x = std::strtod(a->Value(), &end);
    if (*a->Value() == '\0' || *end != '\0' || !std::isfinite(x))
      throw ModelError(element + a->Name() + " = '" + a->Value() + "' is not a finite number");
    *field = x;
  }
}

// eldyn's extension elements of a joint (io/urdf.hpp, docs/formats.md): <eldyn:friction
// viscous coulomb_pos coulomb_neg offset/> over <dynamics>'s values, <eldyn:rotor inertia/>
void read_extensions(const TiXmlElement* joint, const std::string& where, JointSpec& s) {
  if (!joint) return;
  if (const TiXmlElement* f = joint->FirstChildElement("eldyn:friction"))
    read_attributes(*f,
                    {{"viscous", &s.friction.viscous},
                     {"coulomb_pos", &s.friction.coulomb_pos},
                     {"coulomb_neg", &s.friction.coulomb_neg},
                     {"offset", &s.friction.offset}},
                    where);
  if (const TiXmlElement* r = joint->FirstChildElement("eldyn:rotor"))
    read_attributes(*r, {{"inertia", &s.rotor_inertia}}, where);
}

Pose to_isometry(const urdf::Pose& p) {
  Pose X = Pose::Identity();
  const urdf::Rotation& r = p.rotation;
  X.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

// Mass properties in the link frame: I_link = R I R^T, with R the orientation of the inertia
// axes given by <inertial><origin>. No <inertial>: massless.
RigidInertia to_inertia(const urdf::InertialSharedPtr& in) {
  RigidInertia I;
  if (!in) return I;
  const Pose X = to_isometry(in->origin);
  Eigen::Matrix3d J;
  J << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
  I.mass = in->mass;
  I.com = X.translation();
  I.inertia = X.linear() * J * X.linear().transpose();
  return I;
}

// Placement of the child frame at q = value: origin * Rot(axis, value) or origin * Trans(axis
// value).
Pose locked_placement(const urdf::Joint& j, const Eigen::Vector3d& axis, double value) {
  Pose X = to_isometry(j.parent_to_joint_origin_transform);
  if (j.type == urdf::Joint::PRISMATIC) return X * Eigen::Translation3d(value * axis.normalized());
  return X * Eigen::AngleAxisd(value, axis.normalized());
}

// The position a joint is held at: its own lock, or, for a mimic joint of a locked joint
// (through a chain of mimics), multiplier * master's + offset. Empty when it moves.
std::optional<double> held_position(const urdf::ModelInterface& m, const urdf::Joint& j,
                                    const UrdfOptions& options) {
  const urdf::Joint* at = &j;
  double gain = 1, offset = 0;
  for (size_t depth = 0; depth <= m.joints_.size(); ++depth) {
    if (const auto it = options.locked_joints.find(at->name); it != options.locked_joints.end())
      return gain * it->second + offset;
    if (!at->mimic) return std::nullopt;
    const urdf::JointConstSharedPtr master = m.getJoint(at->mimic->joint_name);
    if (!master) return std::nullopt;  // the builder names the missing master
    offset += gain * at->mimic->offset;
    gain *= at->mimic->multiplier;
    at = master.get();
  }
  return std::nullopt;  // a cycle of mimics: the builder names it
}

// The JointSpec of a URDF joint: type, origin, axis, limits, <dynamics> and eldyn's extension
// elements (from its XML element `xml`), <mimic>; locked joints (and the mimic joints of locked
// joints) fixed.
JointSpec to_joint(const urdf::ModelInterface& m, const urdf::Joint& j, const UrdfOptions& options,
                   const std::string& src, const TiXmlElement* xml) {
  const std::string where = src + ": joint '" + j.name + "': ";
  const bool cli = options.build.vocabulary == Vocabulary::command_line;
  if (j.type == urdf::Joint::FLOATING)
    throw ModelError(where +
                     "type 'floating' (a free-flying base): eldyn models fixed-base "
                     "robots; to load the tree below it with its root fixed, make its child '" +
                     j.child_link_name + "' the root (" +
                     (cli ? "--root " + j.child_link_name : std::string("UrdfOptions::root")) +
                     ")");
  if (j.type == urdf::Joint::PLANAR)
    throw ModelError(where +
                     "type 'planar' is not supported (revolute, continuous, prismatic "
                     "and fixed joints are)");
  if (j.type == urdf::Joint::UNKNOWN) throw ModelError(where + "unknown joint type");
  JointSpec s;
  s.name = j.name;
  s.placement = to_isometry(j.parent_to_joint_origin_transform);
  if (j.type == urdf::Joint::FIXED) {
    if (options.locked_joints.count(j.name))
      throw ModelError(where + "is a fixed joint, it cannot be locked");
    return s;
  }
  s.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
  if (const std::optional<double> held = held_position(m, j, options)) {
    if (s.axis.norm() < 1e-12) throw ModelError(where + "axis is the zero vector");
    s.placement = locked_placement(j, s.axis, *held);
    return s;
  }
  // <mimic joint multiplier offset>: q = multiplier q_master + offset
  if (j.mimic) {
    s.mimic = j.mimic->joint_name;
    s.mimic_multiplier = j.mimic->multiplier;
    s.mimic_offset = j.mimic->offset;
  }
  s.type = j.type == urdf::Joint::PRISMATIC ? JointKind::prismatic : JointKind::revolute;
  // <limit>: position limits for revolute and prismatic, not continuous
  // (kNoLimit, where mend_strictness completed a limit the file left out: none)
  if (j.limits) {
    const auto limit = [](double x) {
      return std::abs(x) == detail::kNoLimit
                 ? std::copysign(std::numeric_limits<double>::infinity(), x)
                 : x;
    };
    s.limits.has_position =
        j.type != urdf::Joint::CONTINUOUS &&
        !(std::isinf(limit(j.limits->lower)) && std::isinf(limit(j.limits->upper)));
    if (s.limits.has_position) {
      s.limits.lower = j.limits->lower;
      s.limits.upper = j.limits->upper;
    }
    s.limits.velocity = limit(j.limits->velocity);
    s.limits.effort = limit(j.limits->effort);
  }
  // <dynamics damping friction>: viscous b, Coulomb +f / -f
  if (j.dynamics) {
    s.friction.viscous = j.dynamics->damping;
    s.friction.coulomb_pos = j.dynamics->friction;
    s.friction.coulomb_neg = -j.dynamics->friction;
  }
  read_extensions(xml, src + ": joint '" + j.name + "'", s);
  return s;
}

bool is_fixed(const urdf::ModelInterface& m, const urdf::Joint& j, const UrdfOptions& options) {
  return j.type == urdf::Joint::FIXED || held_position(m, j, options).has_value();
}

// Every name in the options must exist in the file.
void check_option_names(const urdf::ModelInterface& m, const UrdfOptions& options,
                        const std::string& src) {
  if (!options.root.empty() && !m.getLink(options.root))
    throw ModelError(src + ": root link '" + options.root + "' does not exist");
  for (const std::string& tip : options.tips)
    if (!m.getLink(tip)) throw ModelError(src + ": tip link '" + tip + "' does not exist");
  for (const auto& [name, value] : options.locked_joints)
    if (!m.getJoint(name)) throw ModelError(src + ": locked joint '" + name + "' does not exist");
}

// Links on the paths root -> tip (tip and root included); every tip must be below the root.
std::set<std::string> path_links(const urdf::ModelInterface& m, const std::string& root,
                                 const std::vector<std::string>& tips, const std::string& src) {
  std::set<std::string> on_path;
  for (const std::string& tip : tips) {
    std::vector<std::string> path;
    urdf::LinkConstSharedPtr l = m.getLink(tip);
    for (; l && l->name != root; l = l->getParent()) path.push_back(l->name);
    if (!l)
      throw ModelError(src + ": tip link '" + tip + "' is not below the root link '" + root + "'");
    on_path.insert(path.begin(), path.end());
  }
  on_path.insert(root);
  return on_path;
}

// The tree walk: depth-first from the root, children in file order.
class Walker {
 public:
  Walker(const urdf::ModelInterface& m, std::map<std::string, int> order,
         std::map<std::string, const TiXmlElement*> elements, const UrdfOptions& options,
         const std::string& src)
      : m_(m),
        order_(std::move(order)),
        elements_(std::move(elements)),
        options_(options),
        src_(src) {}

  void run(ModelBuilder& b, const std::string& root) {
    if (!options_.tips.empty()) on_path_ = path_links(m_, root, options_.tips, src_);
    visit(b, *m_.getLink(root));
  }

 private:
  // Adds the children of `link`. Without tips everything is kept. With tips: a child on a
  // root -> tip path is kept; off the paths (below a tip too) only fixed joints are followed,
  // their links lumped into the kept link; a movable joint drops its sub-tree.
  void visit(ModelBuilder& b, const urdf::Link& link) {
    for (const urdf::JointSharedPtr& j : children(link)) {
      const bool child_on_path = options_.tips.empty() || on_path_.count(j->child_link_name) > 0;
      const urdf::Link& child = *m_.getLink(j->child_link_name);
      if (!child_on_path && !is_fixed(m_, *j, options_)) {
        warn_dropped(b, *j, child);
        continue;
      }
      LinkSpec spec;
      spec.name = child.name;
      spec.parent = link.name;
      const auto xml = elements_.find(j->name);
      spec.joint = to_joint(m_, *j, options_, src_, xml == elements_.end() ? nullptr : xml->second);
      spec.inertia = to_inertia(child.inertial);
      b.add_link(std::move(spec));
      visit(b, child);
    }
  }

  // The warning for a sub-tree that the tips drop: its joint, its links and their mass.
  void warn_dropped(ModelBuilder& b, const urdf::Joint& j, const urdf::Link& child) const {
    std::vector<std::string> names;
    double mass = 0;
    std::vector<const urdf::Link*> stack{&child};
    while (!stack.empty()) {
      const urdf::Link* l = stack.back();
      stack.pop_back();
      names.push_back(l->name);
      if (l->inertial) mass += l->inertial->mass;
      for (const urdf::LinkSharedPtr& c : l->child_links) stack.push_back(c.get());
    }
    std::string list;
    for (size_t k = 0; k < names.size() && k < 6; ++k) list += (k ? ", '" : "'") + names[k] + "'";
    if (names.size() > 6) list += " and " + std::to_string(names.size() - 6) + " more";
    std::ostringstream s;
    s.precision(4);
    s << src_ << ": the tips drop the sub-tree below joint '" << j.name << "' (link"
      << (names.size() > 1 ? "s " : " ") << list << ", " << mass << " kg)";
    b.add_warning(s.str());
  }

  std::vector<urdf::JointSharedPtr> children(const urdf::Link& link) const {
    std::vector<urdf::JointSharedPtr> js = link.child_joints;
    std::stable_sort(js.begin(), js.end(), [&](const auto& a, const auto& b) {
      return position(a->name) < position(b->name);
    });
    return js;
  }

  int position(const std::string& joint) const {
    const auto it = order_.find(joint);
    return it == order_.end() ? static_cast<int>(order_.size()) : it->second;
  }

  const urdf::ModelInterface& m_;
  std::map<std::string, int> order_;
  std::map<std::string, const TiXmlElement*> elements_;
  const UrdfOptions& options_;
  const std::string& src_;
  std::set<std::string> on_path_;
};

}  // namespace

Model load_urdf_string(const std::string& xml, const UrdfOptions& options,
                       const std::string& source) {
  // the nesting bounded before any XML parser sees the text, then the tree from our own parse
  // (TinyXML, urdfdom's parser), then urdfdom's model
  if (nesting_depth(xml, kMaxXmlDepth) > kMaxXmlDepth)
    throw ModelError(source + ": XML elements nested deeper than " + std::to_string(kMaxXmlDepth) +
                     " levels: not a robot description");
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  TiXmlElement* robot = doc.FirstChildElement("robot");
  // parent links missing from the file mended (or named), then the tree's shape checked
  std::vector<std::string> warnings, problems;
  std::string mended;
  const bool lenient = detail::mend_strictness(robot, source, warnings);
  if (detail::mend_missing_parents(robot, options, warnings, problems) || lenient) {
    TiXmlPrinter printer;
    doc.Accept(&printer);
    mended = printer.CStr();
  }
  // a file that holds xacro and is not URDF as written: the message says to read it as xacro;
  // one that is URDF all the same loads (urdfdom ignores the elements, as ROS's readers do),
  // with a warning, as published files with leftover xacro calls do
  const std::string xacro = first_xacro_element(robot);
  const std::string xacro_note =
      xacro.empty()
          ? ""
          : "; the file holds xacro (" + xacro + "): " + as_xacro_advice(options.build.vocabulary);
  if (problems.empty()) problems = structure_problems(robot);
  if (!problems.empty()) throw ModelError(source + ": " + join(problems) + xacro_note);
  const urdf::ModelInterfaceSharedPtr m = [&] {
    try {
      return parse(mended.empty() ? xml : mended, source);
    } catch (const ModelError& e) {
      throw ModelError(e.what() + xacro_note);
    }
  }();
  if (!xacro.empty())
    warnings.push_back("holds xacro elements, which a URDF reader ignores (the first: " + xacro +
                       "); if it is a xacro file, " + as_xacro_advice(options.build.vocabulary));
  const CycleBreaker breaker{*m};
  check_option_names(*m, options, source);
  const std::string root = options.root.empty() ? m->getRoot()->name : options.root;
  // builder: name, root, source, gravity; the root's own inertia is reported only
  ModelBuilder b(m->getName(), root);
  b.set_source(source, "URDF");
  b.set_gravity(options.gravity);
  b.set_root_inertia(to_inertia(m->getLink(root)->inertial));
  for (const std::string& w : warnings) b.add_warning(source + ": " + w);
  Walker(*m, joint_file_order(robot), joint_elements(robot), options, source).run(b, root);
  return b.build(options.build);
}

Model load_urdf(const std::string& path, const UrdfOptions& options) {
  return load_urdf_string(detail::read_model_file(path), options, path);
}

}  // namespace eldyn
