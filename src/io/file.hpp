// Reading a model file (private to src/io): one set of checks and messages for every format.
#pragma once

#include <string>

namespace eldyn::detail {

/// The largest model file read, in bytes (64 MiB: the largest published robot files are a
/// few MB).
inline constexpr long long kMaxModelFileBytes = 64ll << 20;

/// The whole text of the model file `path`. Throws ModelError "<path>: no such file", "...: is a
/// directory, not a model file", "...: is not a regular file", "...: is larger than 64 MiB",
/// "...: cannot be read".
std::string read_model_file(const std::string& path);

/// The name of the root element of the XML document `text` ("robot", "mujoco", "sdf"): the first
/// element after the byte-order mark, the declaration, processing instructions, comments and the
/// document type. Empty when the text has no element (not XML at all).
std::string xml_root_element(const std::string& text);

}  // namespace eldyn::detail
