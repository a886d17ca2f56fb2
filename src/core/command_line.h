#pragma once
// Values the command line gives in the program's own notations, read once for every
// subcommand that takes them: WIDTHxHEIGHT (--resolution), FIRST:LAST (--frames) and
// INDEX/COUNT (render --plate-share).
#include <cstdint>
#include <string>
#include <utility>

namespace animconv {

// "1280x720"; throws InputError naming the option and what was expected.
std::pair<int, int> parseResolution(const std::string& text);

// "40:59", inclusive; throws InputError naming `option` and what was expected.
std::pair<int64_t, int64_t> parseFrameRange(const std::string& text, const std::string& option = "--frames");

// "2/5": share 2 of 5, 0 <= INDEX < COUNT; throws InputError naming `option` and what was expected.
std::pair<int, int> parseShare(const std::string& text, const std::string& option);

}  // namespace animconv
