#pragma once
// An 8-bit RGB PNG (ISO/IEC 15948) made in memory: every row behind the "sub" filter, one
// IDAT of libdeflate's fastest level, and the frame's metadata as tEXt chunks. Frames are
// written by the thousand: zlib's level 1 through libpng took 7 ms of a 640x360 frame, about
// an eighth of the preview's CPU; libdeflate's level 1 takes under half that and compresses
// better. Any PNG reader opens the result (the muxer reads it back through OpenImageIO).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace animconv::render {

std::string encodePng(int width, int height, const std::vector<uint8_t>& rgb,
                      const std::map<std::string, std::string>& text);

}  // namespace animconv::render
