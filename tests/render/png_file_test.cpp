// The frames' PNG encoder (core/png_file.h): OpenImageIO reads back every pixel and every
// text entry, for odd sizes too, and a wrong pixel count is one clear error.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>
#include <libdeflate.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/png_file.h"
#include "render/image_io.h"
#include "render/shading.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::render;

TEST_CASE("a PNG frame reads back through OpenImageIO with its pixels and text", "[render]") {
  const auto dir = test::scratchDir("render-png");
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {7, 3}, {64, 36}}) {
    std::vector<uint8_t> rgb(static_cast<size_t>(w * h * 3));
    for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>((i * 37u + i / 5u) & 0xFFu);
    const auto path = dir / ("frame-" + std::to_string(w) + ".png");
    writePng(path, w, h, rgb, {{"animconv:hash", "abc123"}, {"Software", "animconv-render"}});
    auto in = OIIO::ImageInput::open(path.string());
    REQUIRE(in);
    const OIIO::ImageSpec& spec = in->spec();
    CHECK(spec.width == w);
    CHECK(spec.height == h);
    CHECK(spec.nchannels == 3);
    CHECK(spec.format == OIIO::TypeDesc::UINT8);
    std::vector<uint8_t> back(rgb.size());
    REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data()));
    in->close();
    CHECK(back == rgb);
    const ImageMetadata m = readImageMetadata(path);
    CHECK(m.at("animconv:hash") == "abc123");
    CHECK(m.at("Software") == "animconv-render");
  }
}

TEST_CASE("a PNG of the wrong pixel count or text key is refused", "[render]") {
  CHECK_THROWS_AS(encodePng(4, 4, std::vector<uint8_t>(10), {}), Error);
  CHECK_THROWS_AS(encodePng(0, 4, {}, {}), Error);
  CHECK_THROWS_AS(encodePng(1, 1, std::vector<uint8_t>(3), {{"", "x"}}), Error);
  CHECK_NOTHROW(encodePng(1, 1, std::vector<uint8_t>(3), {{"k", "v"}}));
}

TEST_CASE("a PNG frame's text is read back without OpenImageIO, and a damaged one reads as none", "[render]") {
  const auto dir = test::scratchDir("render-png-text");
  const std::map<std::string, std::string> text{{"animconv:hash", "abc123"}, {"animconv:settings", "w 64 h 36"}};
  const std::string png = encodePng(2, 2, std::vector<uint8_t>(12, 7), text);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    writeFileAtomic(dir / name, bytes);
    return dir / name;
  };
  CHECK(readPngText(write("whole.png", png)) == text);
  CHECK(readImageMetadata(dir / "whole.png") == text);
  // A byte of the first text chunk's value changed: its CRC fails.
  std::string damaged = png;
  damaged[damaged.find("abc123")] = 'x';
  CHECK(readPngText(write("damaged.png", damaged)) == std::map<std::string, std::string>{});
  // Cut inside the text: nothing is read.
  CHECK(readPngText(write("cut.png", png.substr(0, png.find("abc123") + 2))) == std::map<std::string, std::string>{});
  // Not a PNG at all: another reader's business (readImageMetadata asks OpenImageIO).
  CHECK_FALSE(readPngText(write("frame.exr", "v/1\x01 not a png")).has_value());
  CHECK(readImageMetadata(dir / "frame.exr").empty());
}

namespace {

void putU32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xFFu));
}

void putChunk(std::string& out, const char* type, const std::string& data) {
  putU32(out, static_cast<uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  putU32(out, libdeflate_crc32(0, body.data(), body.size()));
}

// An 8-bit RGB PNG whose row y is filtered with type `filterOf(y)` (ISO/IEC 15948 §9.2), its
// image data cut into IDAT chunks of at most `idatBytes`: what other writers than the render's
// make of the same pixels.
std::string pngWithFilters(int w, int h, const std::vector<uint8_t>& rgb, int (*filterOf)(int), size_t idatBytes) {
  const size_t stride = static_cast<size_t>(w) * 3;
  std::string filtered;
  for (int y = 0; y < h; ++y) {
    const int type = filterOf(y);
    filtered.push_back(static_cast<char>(type));
    const uint8_t* row = &rgb[static_cast<size_t>(y) * stride];
    const uint8_t* up = y > 0 ? row - stride : nullptr;
    for (size_t i = 0; i < stride; ++i) {
      const int a = i >= 3 ? row[i - 3] : 0, b = up ? up[i] : 0, c = up && i >= 3 ? up[i - 3] : 0;
      const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
      const int paeth = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
      const int predictor = type == 1 ? a : type == 2 ? b : type == 3 ? (a + b) / 2 : type == 4 ? paeth : 0;
      filtered.push_back(static_cast<char>(static_cast<uint8_t>(row[i] - predictor)));
    }
  }
  libdeflate_compressor* c = libdeflate_alloc_compressor(6);
  std::string packed(libdeflate_zlib_compress_bound(c, filtered.size()), '\0');
  packed.resize(libdeflate_zlib_compress(c, filtered.data(), filtered.size(), packed.data(), packed.size()));
  libdeflate_free_compressor(c);
  std::string png("\x89PNG\r\n\x1a\n", 8), header;
  putU32(header, static_cast<uint32_t>(w));
  putU32(header, static_cast<uint32_t>(h));
  header += std::string("\x08\x02\x00\x00\x00", 5);
  putChunk(png, "IHDR", header);
  putChunk(png, "tIME", std::string(7, '\1'));  // an ancillary chunk the reader passes over
  for (size_t at = 0; at < packed.size(); at += idatBytes) putChunk(png, "IDAT", packed.substr(at, idatBytes));
  putChunk(png, "IEND", "");
  return png;
}

}  // namespace

TEST_CASE("the render's PNGs are read back without OpenImageIO, other writers' 8-bit RGB too, and others are left to it",
          "[render]") {
  const auto dir = test::scratchDir("render-png-read");
  const int w = 23, h = 11;
  std::vector<uint8_t> rgb(static_cast<size_t>(w * h * 3));
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>((i * 37u + i * i / 7u) & 0xFFu);
  int width = 0, height = 0;
  std::vector<uint8_t> back;
  PngReadBuffers buffers;

  // The render's own.
  writePng(dir / "own.png", w, h, rgb, {{"animconv:hash", "abc"}});
  REQUIRE(readPngRgb8(dir / "own.png", width, height, back, buffers));
  CHECK(width == w);
  CHECK(height == h);
  CHECK(back == rgb);

  // Every filter type, row by row, and the image data in many chunks: the pixels, as
  // OpenImageIO reads them too.
  const auto write = [&dir](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  };
  const auto filters = write("filters.png", pngWithFilters(w, h, rgb, [](int y) { return y % 5; }, 97));
  REQUIRE(readPngRgb8(filters, width, height, back, buffers));
  CHECK(back == rgb);
  auto in = OIIO::ImageInput::open(filters.string());
  REQUIRE(in);
  std::vector<uint8_t> viaOiio(rgb.size());
  REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, viaOiio.data()));
  in->close();
  CHECK(viaOiio == rgb);

  // A filter type that is none of the five, a CRC that fails, a file cut short: false, for
  // OpenImageIO to read or to refuse with its reason.
  CHECK_FALSE(readPngRgb8(write("bad-filter.png", pngWithFilters(w, h, rgb, [](int y) { return y == 4 ? 5 : 0; }, 1 << 20)),
                          width, height, back, buffers));
  std::string damaged = pngWithFilters(w, h, rgb, [](int) { return 1; }, 1 << 20);
  damaged[damaged.size() - 20] ^= 0x40;  // inside the IDAT
  CHECK_FALSE(readPngRgb8(write("damaged.png", damaged), width, height, back, buffers));
  const std::string whole = pngWithFilters(w, h, rgb, [](int) { return 2; }, 1 << 20);
  CHECK_FALSE(readPngRgb8(write("short.png", whole.substr(0, whole.size() - 30)), width, height, back, buffers));
  CHECK_FALSE(readPngRgb8(dir / "none.png", width, height, back, buffers));
  // A header that claims far more pixels than its data could inflate to: refused before a
  // buffer of that size is made.
  std::vector<uint8_t> one(3, 7);
  std::string huge = pngWithFilters(1, 1, one, [](int) { return 0; }, 1 << 20);
  std::string header;
  putU32(header, 60000);
  putU32(header, 60000);
  header += std::string("\x08\x02\x00\x00\x00", 5);
  std::string ihdr;
  putChunk(ihdr, "IHDR", header);
  huge.replace(8, ihdr.size(), ihdr);
  CHECK_FALSE(readPngRgb8(write("huge.png", huge), width, height, back, buffers));
  CHECK(buffers.filtered.size() < 1000);

  // RGBA and 16-bit PNGs (OpenImageIO writes them): not this reader's.
  for (const auto& [name, channels, type] : std::vector<std::tuple<std::string, int, OIIO::TypeDesc>>{
           {"rgba.png", 4, OIIO::TypeDesc::UINT8}, {"deep.png", 3, OIIO::TypeDesc::UINT16}}) {
    INFO(name);
    auto out = OIIO::ImageOutput::create((dir / name).string());
    REQUIRE(out);
    REQUIRE(out->open((dir / name).string(), OIIO::ImageSpec(w, h, channels, type)));
    std::vector<uint16_t> pixels(static_cast<size_t>(w * h * channels), 1000);
    REQUIRE(out->write_image(OIIO::TypeDesc::UINT16, pixels.data()));
    out->close();
    CHECK_FALSE(readPngRgb8(dir / name, width, height, back, buffers));
  }
}

TEST_CASE("linear light becomes the same sRGB codes one value or a frame at a time, the sRGB curve's", "[render]") {
  // Values across the range, each code's edges among them, as a frame's channels come.
  std::vector<float> linear{-1.0f, 0.0f, 1e-9f, 1.0f, 2.0f, 50.0f, std::numeric_limits<float>::quiet_NaN()};
  for (int i = 0; i <= 20000; ++i) linear.push_back(static_cast<float>(i) / 16000.0f);
  std::vector<uint8_t> bulk(linear.size());
  encodeSrgb8(linear.data(), bulk.data(), linear.size());
  for (size_t i = 0; i < linear.size(); ++i) {
    INFO(linear[i]);
    CHECK(bulk[i] == encodeSrgb8(linear[i]));
  }
  // Below the shoulder (0.8) a code is the sRGB curve's, rounded.
  for (float x = 0.0f; x < 0.8f; x += 0.0007f) {
    const double s = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
    INFO(x);
    CHECK(std::abs(static_cast<double>(encodeSrgb8(x)) - s * 255.0) <= 0.5 + 1e-3);
  }
  CHECK(encodeSrgb8(-1.0f) == 0);
  CHECK(encodeSrgb8(50.0f) == 255);
  CHECK(encodeSrgb8(std::numeric_limits<float>::quiet_NaN()) == 0);
}
