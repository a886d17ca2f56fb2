#include "core/command_line.h"

#include <charconv>

#include "core/error.h"

namespace animconv {

std::pair<int, int> parseResolution(const std::string& s) {
  int w = 0, h = 0;
  auto x = s.find('x');
  if (x == std::string::npos ||
      std::from_chars(s.data(), s.data() + x, w).ec != std::errc() ||
      std::from_chars(s.data() + x + 1, s.data() + s.size(), h).ec != std::errc() || w < 16 ||
      h < 16 || w > 7680 || h > 4320)
    throw InputError("--resolution: expected WIDTHxHEIGHT such as 1280x720, found '" + s + "'");
  return {w, h};
}

std::pair<int64_t, int64_t> parseFrameRange(const std::string& s, const std::string& option) {
  int64_t a = 0, b = 0;
  auto colon = s.find(':');
  bool ok = colon != std::string::npos &&
            std::from_chars(s.data(), s.data() + colon, a).ec == std::errc() &&
            std::from_chars(s.data() + colon + 1, s.data() + s.size(), b).ec == std::errc();
  if (!ok || a < 0 || b < a)
    throw InputError(option + ": expected FIRST:LAST frame numbers such as 0:29, found '" + s + "'");
  return {a, b};
}

std::pair<int, int> parseShare(const std::string& s, const std::string& option) {
  int index = 0, count = 0;
  const auto slash = s.find('/');
  const bool ok = slash != std::string::npos &&
                  std::from_chars(s.data(), s.data() + slash, index).ec == std::errc() &&
                  std::from_chars(s.data() + slash + 1, s.data() + s.size(), count).ec == std::errc();
  if (!ok || count < 1 || index < 0 || index >= count)
    throw InputError(option + ": expected INDEX/COUNT with 0 <= INDEX < COUNT, such as 0/5, found '" + s + "'");
  return {index, count};
}

}  // namespace animconv
