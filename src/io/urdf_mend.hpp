// What the URDF loader mends in the XML before urdfdom reads it (private to src/io): what
// urdfdom refuses although eldyn does not read it or the reading is plain, each with a
// warning, and parent links that are not in the file.
#pragma once

#include <eldyn/io/urdf.hpp>
#include <string>
#include <vector>

class TiXmlElement;

namespace eldyn::detail {

/// The value mend_strictness gives a limit the file leaves out (the largest double, written
/// exactly), which the reader takes as no limit (infinite; no position limit when both ends
/// have it).
inline constexpr double kNoLimit = 1.7976931348623157e308;
inline constexpr const char* kNoLimitText = "1.7976931348623157e308";

/// Strictness that protects nothing, mended in `robot` (null: nothing to do): a <robot> without
/// a name is named after the file `source`; a <material> without a name (in a <visual>, or at
/// the top level) is removed, as visuals are not read; tabs and line breaks inside an attribute
/// value become spaces (urdfdom refuses "0 0\n 0.1"); a revolute or prismatic joint without a
/// <limit>, or a <limit> without effort or velocity, gets kNoLimit there (no limit, as Drake
/// reads it). One warning per kind, naming the first place. Returns whether the XML changed.
bool mend_strictness(TiXmlElement* robot, const std::string& source,
                     std::vector<std::string>& warnings);

/// Joints whose parent link is not in the file (Drake's implicit `world`, a gripper file whose
/// parent is the arm's hand, an arm whose parent is the robot's body), mended in the XML before
/// anything else reads it: `world` becomes a link of its own, the fixed world (as Drake and ROS
/// take it; a warning says so); a joint whose child is the --root asked for is dropped (the
/// tree starts below it). Any other is a problem naming the joint, the missing link and how to
/// load the tree below it. Returns whether the XML changed.
bool mend_missing_parents(TiXmlElement* robot, const UrdfOptions& options,
                          std::vector<std::string>& warnings, std::vector<std::string>& problems);

}  // namespace eldyn::detail
