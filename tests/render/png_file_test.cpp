// The frames' PNG encoder (core/png_file.h): OpenImageIO reads back every pixel and every
// text entry, for odd sizes too, and a wrong pixel count is one clear error.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include <cmath>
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
