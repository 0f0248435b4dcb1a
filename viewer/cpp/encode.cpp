// Base64 (RFC 4648, with padding): how the page carries meshes and numeric blocks.
#include "view.hpp"

namespace eldyn::view {

std::string base64(const void* bytes, size_t size) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(bytes);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  // three bytes into four digits; the last group padded with '='
  for (size_t i = 0; i < size; i += 3) {
    const unsigned v =
        (p[i] << 16) | (i + 1 < size ? p[i + 1] << 8 : 0) | (i + 2 < size ? p[i + 2] : 0);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < size ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < size ? kDigits[v & 63] : '=';
  }
  return out;
}

}  // namespace eldyn::view
