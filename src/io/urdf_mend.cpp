// What the URDF loader mends before urdfdom reads the XML (urdf_mend.hpp).
#include "urdf_mend.hpp"

#include <tinyxml.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace eldyn::detail {
namespace {

// "<element> of link 'l1'" / "of joint 'j1'": the element and its link or joint, for warnings
std::string place(const TiXmlElement* e) {
  std::string s = "<";
  s.append(e->Value()).append(">");
  for (const TiXmlNode* p = e->Parent(); p && p->ToElement(); p = p->Parent()) {
    const TiXmlElement* pe = p->ToElement();
    const std::string kind = pe->Value();
    if ((kind == "link" || kind == "joint") && pe->Attribute("name"))
      return s + " of " + kind + " '" + pe->Attribute("name") + "'";
  }
  return s;
}

// the first mended place and how many, as a warning's tail
struct Tally {
  std::string first;
  int count = 0;
  void add(const std::string& where) {
    if (count++ == 0) first = where;
  }
  std::string said() const {
    return count == 1 ? first : first + " and " + std::to_string(count - 1) + " more";
  }
};

// a robot without a name: the file's stem
bool name_robot(TiXmlElement* robot, const std::string& source,
                std::vector<std::string>& warnings) {
  if (robot->Attribute("name")) return false;
  std::string stem = std::filesystem::path(source).stem().string();
  if (stem.empty() || stem.front() == '<') stem = "robot";
  robot->SetAttribute("name", stem);
  warnings.push_back("<robot> has no name: named '" + stem + "' after the file");
  return true;
}

// <material> without a name, in a <visual> or at the top level: removed (visuals are not read)
bool drop_nameless_materials(TiXmlElement* robot, std::vector<std::string>& warnings) {
  std::vector<TiXmlElement*> nameless;
  Tally t;
  const auto collect = [&](TiXmlElement* parent) {
    for (TiXmlElement* m = parent->FirstChildElement("material"); m;
         m = m->NextSiblingElement("material"))
      if (!m->Attribute("name"))
        nameless.push_back(m), t.add(place(m) + " (line " + std::to_string(m->Row()) + ")");
  };
  collect(robot);
  for (TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    for (TiXmlElement* v = l->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      collect(v);
  for (TiXmlElement* m : nameless) m->Parent()->RemoveChild(m);
  if (t.count)
    warnings.push_back("a <material> without a name, which urdfdom refuses: " + t.said() +
                       "; removed (visuals are not read)");
  return t.count > 0;
}

// tabs and line breaks inside attribute values: spaces (a number list split over two lines)
bool flatten_attributes(TiXmlElement* e, Tally& t) {
  bool changed = false;
  for (TiXmlAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    std::string v = a->ValueStr();
    if (v.find_first_of("\n\r\t") == std::string::npos) continue;
    for (char& c : v)
      if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    // and no space at either end: urdfdom reads "3e-11 " (a number, then a line break: Unitree's
    // Dex2-5 hand) as no number
    const size_t first = v.find_first_not_of(' '), last = v.find_last_not_of(' ');
    v = first == std::string::npos ? "" : v.substr(first, last - first + 1);
    a->SetValue(v);
    t.add("attribute '" + std::string(a->Name()) + "' of " + place(e) + " (line " +
          std::to_string(e->Row()) + ")");
    changed = true;
  }
  for (TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
    changed = flatten_attributes(c, t) || changed;
  return changed;
}

// a <limit> that urdfdom requires and the file leaves out: a revolute or prismatic joint
// without one, a <limit> without effort or velocity; completed with kNoLimit (read back as no
// limit: urdf.cpp)
bool complete_limits(TiXmlElement* robot, std::vector<std::string>& warnings) {
  Tally missing, partial;
  const std::string none = kNoLimitText;
  for (TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* type = j->Attribute("type");
    if (!type || (std::string(type) != "revolute" && std::string(type) != "prismatic")) continue;
    const std::string where = "joint '" +
                              std::string(j->Attribute("name") ? j->Attribute("name") : "?") +
                              "' (line " + std::to_string(j->Row()) + ")";
    TiXmlElement* limit = j->FirstChildElement("limit");
    if (!limit) {
      TiXmlElement added("limit");
      for (const char* a : {"lower", "upper", "effort", "velocity"})
        added.SetAttribute(a, (std::string(a) == "lower" ? "-" : "") + none);
      j->InsertEndChild(added);
      missing.add(where);
      continue;
    }
    bool completed = false;
    for (const char* a : {"effort", "velocity"})
      if (!limit->Attribute(a)) limit->SetAttribute(a, none), completed = true;
    if (completed) partial.add(where);
  }
  if (missing.count)
    warnings.push_back("a revolute or prismatic joint without the <limit> urdfdom requires: " +
                       missing.said() + "; read as no limits");
  if (partial.count)
    warnings.push_back("a <limit> without the effort or velocity urdfdom requires: " +
                       partial.said() + "; read as no effort or velocity limit");
  return missing.count + partial.count > 0;
}

}  // namespace

bool mend_strictness(TiXmlElement* robot, const std::string& source,
                     std::vector<std::string>& warnings) {
  if (!robot) return false;
  bool changed = name_robot(robot, source, warnings);
  changed = drop_nameless_materials(robot, warnings) || changed;
  changed = complete_limits(robot, warnings) || changed;
  Tally t;
  if (flatten_attributes(robot, t)) {
    warnings.push_back("a line break or tab inside an attribute value, which urdfdom refuses: " +
                       t.said() + "; read as a space");
    changed = true;
  }
  return changed;
}

namespace {

// Whether a joint that is not fixed hangs below the link `top` (its sub-tree, by the joints'
// parent and child links).
bool moves_below(const TiXmlElement* robot, const std::string& top) {
  std::set<std::string> below = {top};
  for (bool grew = true; grew;) {
    grew = false;
    for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint")) {
      const TiXmlElement* pe = j->FirstChildElement("parent");
      const TiXmlElement* ce = j->FirstChildElement("child");
      const char* parent = pe ? pe->Attribute("link") : nullptr;
      const char* child = ce ? ce->Attribute("link") : nullptr;
      if (!parent || !child || !below.count(parent)) continue;
      const char* type = j->Attribute("type");
      if (type && std::string(type) != "fixed") return true;
      grew = below.insert(child).second || grew;
    }
  }
  return false;
}

}  // namespace

bool mend_missing_parents(TiXmlElement* robot, const UrdfOptions& options,
                          std::vector<std::string>& warnings, std::vector<std::string>& problems) {
  if (!robot) return false;
  std::set<std::string> links;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l;
       l = l->NextSiblingElement("link"))
    if (const char* name = l->Attribute("name")) links.insert(name);
  const bool cli = options.build.vocabulary == Vocabulary::command_line;
  std::vector<TiXmlElement*> dropped;
  bool add_world = false;
  for (TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* pe = j->FirstChildElement("parent");
    const TiXmlElement* ce = j->FirstChildElement("child");
    const char* parent = pe ? pe->Attribute("link") : nullptr;
    const char* child = ce ? ce->Attribute("link") : nullptr;
    if (!parent || !child || links.count(parent)) continue;  // urdfdom names what is missing
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "";
    if (!options.root.empty() && options.root == child) {
      dropped.push_back(j);  // the tree starts at its child
    } else if (std::string(parent) == "world") {
      add_world = true;
    } else if (!moves_below(robot, child)) {
      // a rigid part (a gripper's base, a pedestal): a new root would leave nothing that moves
      problems.push_back("joint '" + name + "': its parent link '" + parent +
                         "' is not in the file, and no joint below it moves: the file is a rigid "
                         "part, with no joint dynamics to compute");
    } else {
      problems.push_back("joint '" + name + "': its parent link '" + parent +
                         "' is not in the file; to load the tree below it, make its child '" +
                         child + "' the root (" +
                         (cli ? "--root " + std::string(child) : std::string("UrdfOptions::root")) +
                         ")");
    }
  }
  for (TiXmlElement* j : dropped) robot->RemoveChild(j);
  if (add_world) {
    TiXmlElement world("link");
    world.SetAttribute("name", "world");
    robot->InsertEndChild(world);
    warnings.push_back(
        "link 'world' is not in the file, though joints name it as their parent: "
        "taken as the fixed world");
  }
  return add_world || !dropped.empty();
}

}  // namespace eldyn::detail
