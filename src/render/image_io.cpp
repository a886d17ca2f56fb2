#include "render/image_io.h"

#include <Imath/half.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_files.h"
#include "core/png_file.h"
#include "render/shading.h"

namespace animconv::render {

namespace {

// `halves`: the pixels' IEEE half-float bits.
void writeExr(const std::filesystem::path& path, int width, int height, const std::vector<uint16_t>& halves,
              const ImageMetadata& metadata) {
  AtomicFile file(path);
  const std::string error = image_files::oiio().writeExr(file.tempPath().string(), width, height, halves.data(), metadata);
  if (!error.empty()) throw Error("cannot write " + path.string() + ": " + error);
  file.commit();
}

}  // namespace

std::vector<uint8_t> toSrgb8(const Image& image) {
  std::vector<uint8_t> px(image.rgb.size());
  encodeSrgb8(image.rgb.data(), px.data(), px.size());
  return px;
}

void writePng(const std::filesystem::path& path, int width, int height, const std::vector<uint8_t>& rgb,
              const ImageMetadata& metadata) {
  writeFileAtomic(path, encodePng(width, height, rgb, metadata));
}

void writeImage(const std::filesystem::path& path, const Image& image, const ImageMetadata& metadata) {
  if (path.extension() == ".exr") {
    std::vector<uint16_t> px(image.rgb.size());
    for (size_t i = 0; i < px.size(); ++i) px[i] = Imath::half(image.rgb[i]).bits();
    writeExr(path, image.width, image.height, px, metadata);
  } else {
    writePng(path, image.width, image.height, toSrgb8(image), metadata);
  }
}

ImageMetadata readImageMetadata(const std::filesystem::path& path) {
  ImageMetadata m;
  if (!std::filesystem::exists(path)) return m;  // a fresh render does not load OpenImageIO
  if (auto text = readPngText(path)) return *text;  // nor does a render that finds its frames
  // An unreadable frame is simply rendered again: its error is not reported.
  if (!image_files::oiio().readAttributes(path.string(), m).empty()) m.clear();
  return m;
}

}  // namespace animconv::render
