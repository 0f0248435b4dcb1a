// libFuzzer target: DH / modified-DH YAML text through eldyn::load_dh_yaml_string. A bad file
// must give a ModelError (or a ResourceError); an accepted one must give finite numbers
// (outputs.hpp). Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <eldyn/io/dh.hpp>
#include <string>

#include "outputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* bytes, size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(bytes), size);
  eldyn::fuzz::check_loader([&] { return eldyn::load_dh_yaml_string(yaml, {}, "fuzz.yaml"); });
  return 0;
}
