#pragma once
// The score picture's canvas: 8-bit RGB pixels drawn with boxes and text, written as a PNG
// (core/png_file.h). FreeType draws the glyphs and fontconfig finds the fonts' files (its
// configuration read once a process).
// OpenImageIO's render_text drew them before; loading its module (core/image_files.h) for it
// took a farm's mux 0.3 s of its 1 s wall and 0.8 CPU-s, most of it in the dynamic loader,
// and now no mux that joins video segments loads OpenImageIO at all.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace animconv::video {

using Rgb = std::array<float, 3>;  // 0..1 a channel; the canvas stores round(255 x)

class ScoreCanvas {
 public:
  ScoreCanvas(int width, int height);  // white
  ~ScoreCanvas();
  ScoreCanvas(const ScoreCanvas&) = delete;
  ScoreCanvas& operator=(const ScoreCanvas&) = delete;

  // The pixels x0..x1, y0..y1 inclusive (clipped to the canvas); an outline unless `fill`.
  void box(int x0, int y0, int x1, int y1, Rgb c, bool fill);
  // Columns x0 .. x1 - 1 and rows y0 .. y1 - 1; no clip (x1 <= x0) is the whole canvas.
  struct Clip {
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  };
  // UTF-8 text from x along the baseline, `size` pixels to the em, in the font fontconfig
  // gives for `font` (a fontconfig name: "DejaVu Sans", "DejaVu Sans:bold"), each glyph's
  // coverage blended over what is there. Throws Error when that family is not installed.
  void text(int x, int baseline, const std::string& utf8, Rgb c, Clip clip, int size, const std::string& font);

  // Throws the Error text() would when `font`'s family is not installed (fontconfig alone).
  static void requireFont(const std::string& font);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<uint8_t>& rgb() const { return rgb_; }  // row after row from the top
  std::string png() const;

 private:
  struct Fonts;
  int width_, height_;
  std::vector<uint8_t> rgb_;
  std::unique_ptr<Fonts> fonts_;  // FreeType and the faces, opened at the first text
};

// The code points of UTF-8 text; a byte that starts no well-formed sequence is U+FFFD.
std::vector<char32_t> codePoints(const std::string& utf8);

}  // namespace animconv::video
