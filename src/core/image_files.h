#pragma once
// Image files through OpenImageIO, which the program loads only when a command first needs it
// (an EXR frame, a frame read back from disk). Linked into the program, OpenImageIO and the
// 260 libraries it needs (OpenCV, GDAL, OpenVDB, DCMTK, ...) took 0.36 s of every start, most
// of a farm task's setup; the renderer writes its PNG frames itself (core/png_file.h) and the
// mux draws the score picture itself (video/score_canvas.h), so neither a fresh render nor a
// mux that joins video segments loads it. The module, animconv-oiio.so, is
// built beside the program (core/oiio_module.cpp) and holds only OpenImageIO calls.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace animconv::image_files {

using Attributes = std::map<std::string, std::string>;  // an image's string attributes

// The module's functions. Those that return a string return an empty one on success, else
// OpenImageIO's message.
struct Functions {
  // A half-float RGB EXR (zip) of `halfPixels` (width * height * 3 IEEE halves) at `path`.
  std::string (*writeExr)(const std::string& path, int width, int height, const uint16_t* halfPixels,
                          const Attributes& attributes);
  // The string attributes of the image at `path`.
  std::string (*readAttributes)(const std::string& path, Attributes& attributes);
  // The image's first three channels as 8-bit RGB, into `pixels` (resized, its buffer reused);
  // `channels` is what the file holds (fewer than 3: nothing is read).
  std::string (*readRgb8)(const std::string& path, int& width, int& height, int& channels,
                          std::vector<uint8_t>& pixels);
};

// The module's functions, loaded on the first call (from the program's folder, else from the
// build folder, for the test programs); throws Error naming the module when it cannot be loaded.
const Functions& oiio();

}  // namespace animconv::image_files
