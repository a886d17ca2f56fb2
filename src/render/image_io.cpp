#include "render/image_io.h"

#include <OpenImageIO/imageio.h>

#include <memory>

#include <Imath/half.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/png_file.h"
#include "render/shading.h"

namespace animconv::render {

namespace OIIO = OIIO_NAMESPACE;

namespace {

void writeExr(const std::filesystem::path& path, int width, int height, const Imath::half* pixels,
              const ImageMetadata& metadata) {
  AtomicFile file(path);
  // The temporary name hides the extension, so the format is named explicitly.
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) throw Error("OpenImageIO: no EXR writer: " + OIIO::geterror());
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::HALF);
  for (const auto& [key, value] : metadata) spec.attribute(key, value);
  spec.attribute("compression", "zip");
  spec.attribute("oiio:ColorSpace", "Linear");
  if (!out->open(file.tempPath().string(), spec))
    throw Error("cannot write " + path.string() + ": " + out->geterror());
  const bool ok = out->write_image(OIIO::TypeDesc::HALF, pixels);
  if (!ok || !out->close()) throw Error("cannot write " + path.string() + ": " + out->geterror());
  file.commit();
}

}  // namespace

std::vector<uint8_t> toSrgb8(const Image& image) {
  std::vector<uint8_t> px(image.rgb.size());
  for (size_t i = 0; i < px.size(); ++i) px[i] = encodeSrgb8(image.rgb[i]);
  return px;
}

void writePng(const std::filesystem::path& path, int width, int height, const std::vector<uint8_t>& rgb,
              const ImageMetadata& metadata) {
  writeFileAtomic(path, encodePng(width, height, rgb, metadata));
}

void writeImage(const std::filesystem::path& path, const Image& image, const ImageMetadata& metadata) {
  if (path.extension() == ".exr") {
    std::vector<Imath::half> px(image.rgb.size());
    for (size_t i = 0; i < px.size(); ++i) px[i] = Imath::half(image.rgb[i]);
    writeExr(path, image.width, image.height, px.data(), metadata);
  } else {
    writePng(path, image.width, image.height, toSrgb8(image), metadata);
  }
}

ImageMetadata readImageMetadata(const std::filesystem::path& path) {
  ImageMetadata m;
  if (!std::filesystem::exists(path)) return m;
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    OIIO::geterror();  // clear the message: an unreadable frame is simply rendered again
    return m;
  }
  for (const auto& p : in->spec().extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING) m[p.name().string()] = p.get_string();
  in->close();
  return m;
}

}  // namespace animconv::render
