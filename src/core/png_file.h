#pragma once
// An 8-bit RGB PNG (ISO/IEC 15948) made in memory: every row behind the "sub" filter, one
// IDAT of libdeflate's fastest level, and metadata as tEXt chunks; the render's frames and the
// mux's score picture (video/score_canvas.h). Frames are written by the thousand: zlib's
// level 1 through libpng took 7 ms of a 640x360 frame, about an eighth of the preview's CPU;
// libdeflate's level 1 takes under half that and compresses better. Any PNG reader opens the
// result (the muxer reads frames back with readPngRgb8 below, others through OpenImageIO).
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace animconv {

std::string encodePng(int width, int height, const std::vector<uint8_t>& rgb,
                      const std::map<std::string, std::string>& text);

// The tEXt chunks before the image data of the PNG at `path`, as encodePng writes them: what
// a render reads of each frame on disk to know whether it is done, without loading
// OpenImageIO (core/image_files.h) for it. Empty when a chunk is cut short or fails its CRC;
// nullopt when the file is not a PNG. Text after the image data, compressed or international
// text (zTXt, iTXt) is not read: a frame holding its key only there is drawn again.
std::optional<std::map<std::string, std::string>> readPngText(const std::filesystem::path& path);

// The pixels of the PNG at `path` into `rgb` (its buffer reused: width * height * 3 bytes,
// rows from the top), when it is a PNG as encodePng writes its frames: 8-bit truecolour, not
// interlaced; any of the five row filters (§9.2) and any split of the image data into IDAT
// chunks are read, and every chunk's CRC is checked. False for any other PNG, and for a
// damaged one: the caller reads those through OpenImageIO, which names what is wrong. The mux
// decodes thousands of frames, some of them at a farm task's end (docs/farm.md); this spares
// it OpenImageIO's load (0.3 s of a task's end) and inflates them with libdeflate.
// What the reader needs besides the pixels, kept by the caller from frame to frame: fresh
// buffers' pages cost a mux more than the reading.
struct PngReadBuffers {
  std::string file;
  std::vector<uint8_t> idat, filtered;
};
bool readPngRgb8(const std::filesystem::path& path, int& width, int& height, std::vector<uint8_t>& rgb,
                 PngReadBuffers& buffers);

}  // namespace animconv
