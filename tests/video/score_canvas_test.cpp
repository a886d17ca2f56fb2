// The score picture's canvas (video/score_canvas.h): boxes, text drawn by FreeType in the
// fonts fontconfig finds, clipping, and the PNG it makes.
#include <catch2/catch.hpp>

#include <OpenImageIO/imageio.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "test_support.h"
#include "video/score_canvas.h"
#include "video/score_picture.h"

using namespace animconv;
using video::ScoreCanvas;

namespace {

constexpr video::Rgb kBlack{0, 0, 0};

// Darkness summed over the columns x0..x1-1 and rows y0..y1-1 (255 a black channel).
long ink(const ScoreCanvas& c, int x0, int x1, int y0, int y1) {
  long sum = 0;
  for (int y = std::max(y0, 0); y < std::min(y1, c.height()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, c.width()); ++x)
      for (int k = 0; k < 3; ++k) sum += 255 - c.rgb()[(static_cast<size_t>(y) * static_cast<size_t>(c.width()) + static_cast<size_t>(x)) * 3 + static_cast<size_t>(k)];
  return sum;
}

// The rightmost column with any ink, or -1.
int lastInkColumn(const ScoreCanvas& c) {
  for (int x = c.width() - 1; x >= 0; --x)
    if (ink(c, x, x + 1, 0, c.height()) > 0) return x;
  return -1;
}

}  // namespace

TEST_CASE("UTF-8 text becomes code points, and a broken sequence one replacement each byte", "[video]") {
  CHECK(video::codePoints("ab") == std::vector<char32_t>{'a', 'b'});
  CHECK(video::codePoints("perch\xC3\xA9") == std::vector<char32_t>{'p', 'e', 'r', 'c', 'h', 0xE9});
  CHECK(video::codePoints("\xE2\x82\xAC\xF0\x9F\x98\x80") == std::vector<char32_t>{0x20AC, 0x1F600});
  CHECK(video::codePoints("\x80") == std::vector<char32_t>{0xFFFD});                   // a lone continuation
  CHECK(video::codePoints("\xC0\x80") == std::vector<char32_t>{0xFFFD, 0xFFFD});       // overlong
  CHECK(video::codePoints("a\xE2\x82") == std::vector<char32_t>{'a', 0xFFFD, 0xFFFD});  // cut short
  CHECK(video::codePoints("\xED\xA0\x80") == std::vector<char32_t>{0xFFFD, 0xFFFD, 0xFFFD});  // a surrogate
}

TEST_CASE("text is drawn from its baseline in the font asked for, bold heavier", "[video]") {
  ScoreCanvas regular(200, 40), bold(200, 40);
  regular.text(10, 25, "Gilbert", kBlack, {}, 16, "DejaVu Sans");
  bold.text(10, 25, "Gilbert", kBlack, {}, 16, "DejaVu Sans:bold");
  const long drawn = ink(regular, 0, 200, 0, 40);
  CHECK(drawn > 0);
  CHECK(ink(regular, 10, 200, 25 - 16, 25 + 5) == drawn);  // all between the ascent and the descent, from x
  CHECK(ink(bold, 0, 200, 0, 40) > drawn * 5 / 4);
  // Accented letters have their glyphs: "perché" reaches further right than "perch".
  ScoreCanvas accented(200, 40), plain(200, 40);
  accented.text(10, 25, "perch\xC3\xA9", kBlack, {}, 16, "DejaVu Sans");
  plain.text(10, 25, "perch", kBlack, {}, 16, "DejaVu Sans");
  CHECK(lastInkColumn(accented) > lastInkColumn(plain) + 4);
}

TEST_CASE("text stays inside its clip and the canvas", "[video]") {
  ScoreCanvas whole(200, 40), clipped(200, 40);
  whole.text(10, 25, "withdraw fifty dollars", kBlack, {}, 16, "DejaVu Sans");
  clipped.text(10, 25, "withdraw fifty dollars", kBlack, {10, 60, 0, 40}, 16, "DejaVu Sans");
  CHECK(ink(clipped, 60, 200, 0, 40) == 0);
  CHECK(ink(clipped, 10, 60, 0, 40) == ink(whole, 10, 60, 0, 40));
  CHECK(ink(whole, 60, 200, 0, 40) > 0);
  // Rows too: a lane's label is cut at its lane's bottom (video/score_picture.cpp).
  ScoreCanvas rows(200, 40), unclipped(200, 40);
  rows.text(10, 25, "Gilbert, George", kBlack, {0, 200, 0, 20}, 16, "DejaVu Sans");
  unclipped.text(10, 25, "Gilbert, George", kBlack, {}, 16, "DejaVu Sans");
  CHECK(ink(rows, 0, 200, 20, 40) == 0);
  CHECK(ink(unclipped, 0, 200, 20, 40) > 0);
  CHECK(ink(rows, 0, 200, 0, 20) == ink(unclipped, 0, 200, 0, 20));
  // Past the canvas's edges nothing is written: a canvas that shows a window of a larger one
  // holds exactly the larger one's pixels there.
  ScoreCanvas small(20, 10), large(60, 30);
  small.text(-5, 8, "Gilbert", kBlack, {}, 24, "DejaVu Sans");
  large.text(15, 18, "Gilbert", kBlack, {}, 24, "DejaVu Sans");
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x)
      CHECK(ink(small, x, x + 1, y, y + 1) == ink(large, x + 20, x + 21, y + 10, y + 11));
  const long drawn = ink(small, 0, 20, 0, 10);
  CHECK(drawn > 0);
  small.box(-10, -10, 30, 30, {0.5f, 0.5f, 0.5f}, false);  // every edge outside: nothing drawn
  CHECK(ink(small, 0, 20, 0, 10) == drawn);
}

TEST_CASE("boxes fill or outline their inclusive corners", "[video]") {
  ScoreCanvas c(10, 10);
  c.box(2, 2, 5, 5, kBlack, true);
  CHECK(ink(c, 0, 10, 0, 10) == 16 * 3 * 255);
  CHECK(ink(c, 2, 6, 2, 6) == 16 * 3 * 255);
  ScoreCanvas outline(10, 10);
  outline.box(2, 2, 5, 5, kBlack, false);
  CHECK(ink(outline, 0, 10, 0, 10) == 12 * 3 * 255);  // the square's 12 border pixels
  CHECK(ink(outline, 3, 5, 3, 5) == 0);
}

TEST_CASE("a font family that is not installed is one clear error", "[video]") {
  ScoreCanvas c(10, 10);
  try {
    c.text(0, 8, "x", kBlack, {}, 8, "Animconv Missing Family");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("'Animconv Missing Family' is not installed"));
  }
  CHECK(ink(c, 0, 10, 0, 10) == 0);
  // What run and check ask before the first stage (cli/preflight.h), with the same words.
  CHECK_THROWS_WITH(ScoreCanvas::requireFont("Animconv Missing Family"), Catch::Contains("fonts-dejavu-core"));
  CHECK_NOTHROW(ScoreCanvas::requireFont("DejaVu Sans:bold"));
  CHECK_NOTHROW(video::requireScoreFonts());
}

TEST_CASE("the canvas's PNG reads back through OpenImageIO with its pixels", "[video]") {
  ScoreCanvas c(31, 7);
  c.box(24, 1, 30, 4, {0.12f, 0.35f, 0.70f}, true);  // right of the text
  c.text(1, 6, "AU1", kBlack, {}, 7, "DejaVu Sans");
  const auto path = test::scratchDir("video-score-canvas") / "canvas.png";
  writeFileAtomic(path, c.png());
  auto in = OIIO::ImageInput::open(path.string());
  REQUIRE(in);
  REQUIRE(in->spec().width == 31);
  REQUIRE(in->spec().height == 7);
  REQUIRE(in->spec().nchannels == 3);
  std::vector<uint8_t> pixels(31 * 7 * 3);
  REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));
  CHECK(pixels == c.rgb());
  CHECK(pixels[(2 * 31 + 27) * 3 + 2] == 179);  // round(0.70 x 255)
}
