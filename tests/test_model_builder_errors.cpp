// ModelBuilder::build reports every problem of a model in one ModelError, one line each (the
// promise of model_builder.hpp): names, parents, connectivity, joints and inertias together.
#include <gtest/gtest.h>

#include <eldyn/model_builder.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "model_error.hpp"

namespace {

using eldyn::JointKind;
using eldyn::LinkSpec;

LinkSpec link(const std::string& name, const std::string& parent, const std::string& joint) {
  LinkSpec l;
  l.name = name;
  l.parent = parent;
  l.joint.name = joint;
  l.joint.type = JointKind::revolute;
  l.inertia = {1.0, {0, 0, 0.1}, Eigen::Matrix3d::Identity() * 0.01};
  return l;
}

std::vector<std::string> lines_of(const std::string& message) {
  std::vector<std::string> lines;
  std::istringstream s(message);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

TEST(ModelBuilderErrors, EveryProblemOfTheLinksIsReportedAtOnce) {
  eldyn::ModelBuilder b("broken");
  b.set_source("broken.urdf", "urdf");
  b.add_link(link("a", "world", "ja"));
  b.add_link(link("a", "world", "jb"));    // a link name used twice
  b.add_link(link("c", "a", "ja"));        // a joint name used twice
  b.add_link(link("d", "nowhere", "jd"));  // an unknown parent
  b.add_link(link("e", "d", "je"));        // below the unknown parent: not repeated
  b.add_link(link("f", "g", "jf"));        // f and g: a loop, not connected
  b.add_link(link("g", "f", "jg"));
  LinkSpec zero_axis = link("h", "a", "jh");
  zero_axis.joint.axis = Eigen::Vector3d::Zero();  // a joint problem
  b.add_link(zero_axis);
  LinkSpec empty = link("", "a", "jx");  // an empty name
  b.add_link(empty);
  const std::vector<std::string> got = lines_of(eldyn::testing::error_of([&] { b.build(); }));
  const std::vector<std::string> expected = {
      "broken.urdf: link 'a': link name is used twice",
      "broken.urdf: a link has an empty name",
      "broken.urdf: joint 'ja': joint name is used twice",
      "broken.urdf: joint 'jd': parent link 'nowhere' does not exist",
      "broken.urdf: joint 'jh': axis is the zero vector",
      "broken.urdf: link 'f': not connected to the root 'world' (a loop or a second root)",
      "broken.urdf: link 'g': not connected to the root 'world' (a loop or a second root)",
  };
  EXPECT_EQ(got, expected);
}

}  // namespace
