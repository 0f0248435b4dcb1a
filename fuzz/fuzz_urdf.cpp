// libFuzzer target: URDF text through eldyn::load_urdf_string. A bad file must give a
// ModelError (or a ResourceError for a model too large to hold); an accepted one must give
// finite numbers (outputs.hpp). Anything else (a crash, a sanitizer report, another exception
// escaping, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <eldyn/io/urdf.hpp>
#include <string>

#include "outputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* bytes, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(bytes), size);
  eldyn::fuzz::check_loader([&] { return eldyn::load_urdf_string(xml, {}, "fuzz.urdf"); });
  return 0;
}
