#include "file.hpp"

#include <eldyn/error.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace eldyn::detail {

std::string read_model_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  // what the path is: only a regular file of bounded size is read
  if (!fs::exists(status)) throw ModelError(path + ": no such file");
  if (fs::is_directory(status)) throw ModelError(path + ": is a directory, not a model file");
  if (!fs::is_regular_file(status))
    throw ModelError(path + ": is not a regular file (a device, a pipe or a socket)");
  const auto size = fs::file_size(path, ec);
  if (!ec && size > static_cast<std::uintmax_t>(kMaxModelFileBytes))
    throw ModelError(path + ": is larger than 64 MiB (" + std::to_string(size >> 20) +
                     " MiB), too large for a model file");
  // the text
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ModelError(path + ": cannot be read (permission denied?)");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw ModelError(path + ": cannot be read");
  return text.str();
}

}  // namespace eldyn::detail
