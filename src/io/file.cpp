#include "file.hpp"

#include <cctype>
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

std::string xml_root_element(const std::string& text) {
  size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // UTF-8 byte-order mark
  // skip whatever comes before the root: blanks, <?...?>, <!--...-->, <!DOCTYPE ... [...]>
  const auto skip_past = [&](const char* end) {
    const size_t e = text.find(end, i);
    i = e == std::string::npos ? text.size() : e + std::char_traits<char>::length(end);
  };
  while (i < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else if (text.compare(i, 2, "<?") == 0) {
      skip_past("?>");
    } else if (text.compare(i, 4, "<!--") == 0) {
      skip_past("-->");
    } else if (text.compare(i, 2, "<!") == 0) {
      // a document type with an internal subset ends after its ']'
      const size_t bracket = text.find('[', i), close = text.find('>', i);
      if (bracket < close) {
        i = bracket;
        skip_past("]");
      }
      skip_past(">");
    } else {
      break;
    }
  }
  if (i >= text.size() || text[i] != '<') return {};
  // the element name: up to a blank, '>' or '/'
  size_t e = i + 1;
  while (e < text.size() && !std::isspace(static_cast<unsigned char>(text[e])) && text[e] != '>' &&
         text[e] != '/')
    ++e;
  return text.substr(i + 1, e - i - 1);
}

}  // namespace eldyn::detail
