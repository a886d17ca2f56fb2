#pragma once
// How the render stage names its frames, for the stages after it: frame f is
// frames/NNNNN.png (five digits from 00000), or .exr for linear half float. Header only, so
// mux names the frames without linking the renderer.
#include <cstdint>
#include <filesystem>
#include <string_view>

#include <fmt/format.h>

namespace animconv::render {

inline std::filesystem::path framePath(const std::filesystem::path& framesDir, int64_t frame,
                                       std::string_view extension = ".png") {
  return framesDir / fmt::format("{:05d}{}", frame, extension);
}

}  // namespace animconv::render
