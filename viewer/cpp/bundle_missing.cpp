// The viewer's script when this build could not bundle it (no Node.js, or viewer/'s npm modules
// not installed): `eldyn view` then says why. ELDYN_VIEWER_MISSING is CMake's reason.
#include "view.hpp"

namespace eldyn::view {

bool available() {
  return false;
}

std::string unavailable_reason() {
  return std::string("eldyn view: this eldyn was built without the viewer (") +
         ELDYN_VIEWER_MISSING + ")";
}

const char* bundle() {
  return "";
}

}  // namespace eldyn::view
