#pragma once
// A short clip of the bank scene made by the real pipeline: the stages up to speak first,
// to find where Gilbert's first turn is voiced, then `animconv run` on 15 frames (half a
// second) of it at a small size and one sample per pixel.
#include <filesystem>
#include <string>
#include <utility>

#include "speech/timeline.h"
#include "test_support.h"

namespace animconv::test {

constexpr const char* kBankScene = "scenes/bank.json";
constexpr int kClipFrames = 15;

inline std::string shellQuoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// animconv <args> --out dir, failing the test with the program's output when it fails.
inline CommandResult animconv(const std::string& args, const std::filesystem::path& out) {
  return runCommand(animconvBinary() + " " + args + " --out " + shellQuoted(out));
}

// Frames FIRST:LAST starting 0.3 s into the first turn, where its words are spoken.
inline std::pair<int64_t, int64_t> voicedFrames(const speech::Timeline& t, double fps) {
  const auto first = static_cast<int64_t>((t.turns.at(0).start + 0.3) * fps);
  return {first, first + kClipFrames - 1};
}

inline std::string framesOption(const std::pair<int64_t, int64_t>& f) {
  return "--frames " + std::to_string(f.first) + ":" + std::to_string(f.second);
}

}  // namespace animconv::test
