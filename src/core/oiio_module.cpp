// animconv-oiio.so: the OpenImageIO calls of core/image_files.h, in a module the program loads
// when it first needs one. It links OpenImageIO alone (no animconv library: their state, such
// as the batch of outputs of core/atomic_file.h, lives once, in the program).
#include <OpenImageIO/imageio.h>

#include "core/image_files.h"

namespace animconv::image_files {
namespace {

namespace OIIO = OIIO_NAMESPACE;

std::string writeExr(const std::string& path, int width, int height, const uint16_t* halfPixels,
                     const Attributes& attributes) {
  // A temporary name hides the extension, so the format is named explicitly.
  auto out = OIIO::ImageOutput::create("openexr");
  if (!out) return "no EXR writer: " + OIIO::geterror();
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::HALF);
  for (const auto& [key, value] : attributes) spec.attribute(key, value);
  spec.attribute("compression", "zip");
  spec.attribute("oiio:ColorSpace", "Linear");
  if (!out->open(path, spec)) return out->geterror();
  if (!out->write_image(OIIO::TypeDesc::HALF, halfPixels) || !out->close()) return out->geterror();
  return {};
}

std::string readAttributes(const std::string& path, Attributes& attributes) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return OIIO::geterror();  // read, and so cleared
  for (const auto& p : in->spec().extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING) attributes[p.name().string()] = p.get_string();
  in->close();
  return {};
}

std::string readRgb8(const std::string& path, int& width, int& height, int& channels, std::vector<uint8_t>& pixels) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width, height = spec.height, channels = spec.nchannels;
  if (channels < 3) return {};
  pixels.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) * 3);
  // 8-bit RGB is read as it is stored; anything else is converted, through a buffer
  // OpenImageIO allocates (64 MB), which glibc's perturbation would fill (cli/cmd_mux.cpp).
  const bool native = spec.nchannels == 3 && spec.format == OIIO::TypeDesc::UINT8;
  const bool ok = native ? in->read_native_scanlines(0, 0, 0, spec.height, 0, pixels.data())
                         : in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data());
  return ok ? std::string() : in->geterror();
}

const Functions kFunctions{writeExr, readAttributes, readRgb8};

}  // namespace
}  // namespace animconv::image_files

extern "C" __attribute__((visibility("default"))) const animconv::image_files::Functions* animconv_oiio_functions() {
  return &animconv::image_files::kFunctions;
}
