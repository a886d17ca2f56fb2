#pragma once
// Image files through OpenImageIO, which the program loads only when a command first needs it
// (an EXR frame, a frame read back from disk, the score picture). Linked into the program,
// OpenImageIO and the 260 libraries it needs (OpenCV, GDAL, OpenVDB, DCMTK, ...) took 0.36 s
// of every start, most of a farm task's setup; the renderer writes its PNG frames itself
// (render/png_file.h), so a fresh render never loads it. The module, animconv-oiio.so, is
// built beside the program (core/oiio_module.cpp) and holds only OpenImageIO calls.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace animconv::image_files {

using Attributes = std::map<std::string, std::string>;  // an image's string attributes
using Rgb = std::array<float, 3>;

// An 8-bit RGB picture drawn with boxes and text (OpenImageIO's render_box and render_text).
class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual void fill(Rgb c) = 0;
  // The pixels x0..x1, y0..y1 inclusive; an outline unless `fill`.
  virtual void box(int x0, int y0, int x1, int y1, Rgb c, bool fill) = 0;
  // Text from x along the baseline, clipped to columns clip.x0 .. clip.x1 - 1 and rows
  // clip.y0 .. clip.y1 - 1 when clip.x1 > clip.x0.
  struct Clip {
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  };
  virtual void text(int x, int baseline, const std::string& s, Rgb c, Clip clip, int size, const std::string& font) = 0;
  // The picture as PNG bytes; empty, with `error` set, when it cannot be encoded.
  virtual std::vector<unsigned char> png(std::string& error) const = 0;
};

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
  std::unique_ptr<Canvas> (*makeCanvas)(int width, int height);
};

// The module's functions, loaded on the first call (from the program's folder, else from the
// build folder, for the test programs); throws Error naming the module when it cannot be loaded.
const Functions& oiio();

}  // namespace animconv::image_files
