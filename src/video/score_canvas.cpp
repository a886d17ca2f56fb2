#include "video/score_canvas.h"

#include <fontconfig/fontconfig.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "core/error.h"
#include "core/png_file.h"

namespace animconv::video {

namespace {

uint8_t toByte(float c) { return static_cast<uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255.0f)); }

const char* fcText(const FcChar8* s) { return reinterpret_cast<const char*>(s); }

// Whether one of the pattern's family names is `family` (a font lists its family in several
// languages).
bool hasFamily(FcPattern* pattern, const std::string& family) {
  FcChar8* name = nullptr;
  for (int i = 0; FcPatternGetString(pattern, FC_FAMILY, i, &name) == FcResultMatch; ++i)
    if (family == fcText(name)) return true;
  return false;
}

// fontconfig's configuration and its cache of the installed fonts, read once a process (a
// few tens of milliseconds) and kept: the checks before a run and the picture share it. It
// is destroyed at exit: fontconfig links its parts by offsets, which LeakSanitizer does not
// follow, so a configuration left to the end would be reported as leaked.
FcConfig* fontConfig() {
  static const std::unique_ptr<FcConfig, void (*)(FcConfig*)> config(FcInitLoadConfigAndFonts(), FcConfigDestroy);
  if (!config) throw Error("fontconfig cannot load its configuration");
  return config.get();
}

struct FontFile {
  std::string path;
  int index = 0;  // the face within a collection
};

// The font fontconfig matches to `name`. fontconfig always offers some font; one of another
// family would draw the score in another face on each machine.
FontFile fontFile(const std::string& name) {
  using Pattern = std::unique_ptr<FcPattern, void (*)(FcPattern*)>;
  const Pattern pattern(FcNameParse(reinterpret_cast<const FcChar8*>(name.c_str())), FcPatternDestroy);
  FcChar8* family = nullptr;
  if (!pattern || FcPatternGetString(pattern.get(), FC_FAMILY, 0, &family) != FcResultMatch)
    throw Error(fmt::format("'{}' is not a font name fontconfig reads (a family first: \"DejaVu Sans:bold\")", name));
  const std::string wanted = fcText(family);
  FcConfig* config = fontConfig();
  FcConfigSubstitute(config, pattern.get(), FcMatchPattern);
  FcDefaultSubstitute(pattern.get());
  FcResult result = FcResultNoMatch;
  const Pattern match(FcFontMatch(config, pattern.get(), &result), FcPatternDestroy);
  FcChar8* path = nullptr;
  if (!match || !hasFamily(match.get(), wanted) || FcPatternGetString(match.get(), FC_FILE, 0, &path) != FcResultMatch)
    throw Error(fmt::format("the font '{}' is not installed (the score picture's text is drawn in it; Debian's "
                            "package fonts-dejavu-core has it)",
                            name));
  FontFile file{fcText(path), 0};
  FcPatternGetInteger(match.get(), FC_INDEX, 0, &file.index);  // 0 when the match names none
  return file;
}

}  // namespace

// FreeType's library and the faces opened so far, by fontconfig name, and the size each was
// last set to.
struct ScoreCanvas::Fonts {
  struct Face {
    FT_Face face = nullptr;
    int size = 0;
  };
  FT_Library library = nullptr;
  std::map<std::string, Face> faces;

  Fonts() {
    if (FT_Init_FreeType(&library) != 0) throw Error("FreeType cannot start");
  }
  ~Fonts() {
    for (auto& [name, f] : faces) FT_Done_Face(f.face);
    FT_Done_FreeType(library);
  }
  Fonts(const Fonts&) = delete;
  Fonts& operator=(const Fonts&) = delete;

  // The face of `name` at `size` pixels to the em.
  FT_Face face(const std::string& name, int size) {
    auto it = faces.find(name);
    if (it == faces.end()) {
      const FontFile file = fontFile(name);
      FT_Face face = nullptr;
      if (FT_New_Face(library, file.path.c_str(), file.index, &face) != 0)
        throw Error(fmt::format("FreeType cannot open the font file {} (for '{}')", file.path, name));
      it = faces.emplace(name, Face{face, 0}).first;
    }
    Face& f = it->second;
    if (f.size != size) {  // setting a size again would run the font's hinting set-up again
      if (FT_Set_Pixel_Sizes(f.face, 0, static_cast<FT_UInt>(size)) != 0)
        throw Error(fmt::format("the font '{}' has no size of {} pixels", name, size));
      f.size = size;
    }
    return f.face;
  }
};

void ScoreCanvas::requireFont(const std::string& font) { fontFile(font); }

ScoreCanvas::ScoreCanvas(int width, int height)
    : width_(width), height_(height), rgb_(static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0)) * 3, 255) {
  if (width <= 0 || height <= 0) throw Error(fmt::format("a score picture of {}x{} pixels", width, height));
}

ScoreCanvas::~ScoreCanvas() = default;

void ScoreCanvas::box(int x0, int y0, int x1, int y1, Rgb c, bool fill) {
  if (!fill) {
    box(x0, y0, x1, y0, c, true), box(x0, y1, x1, y1, c, true);
    box(x0, y0, x0, y1, c, true), box(x1, y0, x1, y1, c, true);
    return;
  }
  const uint8_t px[3] = {toByte(c[0]), toByte(c[1]), toByte(c[2])};
  x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width_ - 1), y1 = std::min(y1, height_ - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) std::copy_n(px, 3, &rgb_[(static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(x)) * 3]);
}

void ScoreCanvas::text(int x, int baseline, const std::string& utf8, Rgb c, Clip clip, int size, const std::string& font) {
  if (utf8.empty()) return;
  if (!fonts_) fonts_ = std::make_unique<Fonts>();
  const FT_Face face = fonts_->face(font, std::max(size, 1));
  if (clip.x1 <= clip.x0) clip = {0, width_, 0, height_};
  const int cx0 = std::max(clip.x0, 0), cx1 = std::min(clip.x1, width_);
  const int cy0 = std::max(clip.y0, 0), cy1 = std::min(clip.y1, height_);
  const float ink[3] = {toByte(c[0]) * 1.0f, toByte(c[1]) * 1.0f, toByte(c[2]) * 1.0f};
  const bool kerning = FT_HAS_KERNING(face);
  FT_Pos pen = 0;  // 26.6 fixed point, from x
  FT_UInt previous = 0;
  for (const char32_t code : codePoints(utf8)) {
    const FT_UInt glyph = FT_Get_Char_Index(face, code);
    if (kerning && previous != 0 && glyph != 0) {
      FT_Vector kern{0, 0};
      if (FT_Get_Kerning(face, previous, glyph, FT_KERNING_DEFAULT, &kern) == 0) pen += kern.x;
    }
    if (FT_Load_Glyph(face, glyph, FT_LOAD_RENDER) != 0)
      throw Error(fmt::format("FreeType cannot draw U+{:04X} in the font '{}'", static_cast<uint32_t>(code), font));
    const FT_GlyphSlot g = face->glyph;
    const FT_Bitmap& bitmap = g->bitmap;
    if (bitmap.pixel_mode != FT_PIXEL_MODE_GRAY && bitmap.rows > 0)
      throw Error(fmt::format("the font '{}' draws U+{:04X} in other than grey levels", font, static_cast<uint32_t>(code)));
    // The bitmap's top row: its first in memory, or its last when the rows run upward.
    const unsigned char* top = bitmap.pitch >= 0 || bitmap.rows == 0
                                   ? bitmap.buffer
                                   : bitmap.buffer - static_cast<std::ptrdiff_t>(bitmap.rows - 1) * bitmap.pitch;
    const int left = x + static_cast<int>(pen >> 6) + g->bitmap_left, topRow = baseline - g->bitmap_top;
    for (unsigned r = 0; r < bitmap.rows; ++r) {
      const int y = topRow + static_cast<int>(r);
      if (y < cy0 || y >= cy1) continue;
      const unsigned char* coverage = top + static_cast<std::ptrdiff_t>(r) * bitmap.pitch;
      for (unsigned col = 0; col < bitmap.width; ++col) {
        const int px = left + static_cast<int>(col);
        if (px < cx0 || px >= cx1 || coverage[col] == 0) continue;
        const float a = static_cast<float>(coverage[col]) / 255.0f;
        uint8_t* dst = &rgb_[(static_cast<size_t>(y) * static_cast<size_t>(width_) + static_cast<size_t>(px)) * 3];
        for (int k = 0; k < 3; ++k) dst[k] = static_cast<uint8_t>(std::lround(dst[k] + (ink[k] - dst[k]) * a));
      }
    }
    pen += g->advance.x;
    previous = glyph;
  }
}

std::string ScoreCanvas::png() const { return encodePng(width_, height_, rgb_, {}); }

std::vector<char32_t> codePoints(const std::string& utf8) {
  static constexpr char32_t kLeast[4] = {0, 0x80, 0x800, 0x10000};  // below these a sequence is overlong
  std::vector<char32_t> out;
  size_t i = 0;
  while (i < utf8.size()) {
    const auto lead = static_cast<unsigned char>(utf8[i]);
    const int more = lead < 0x80 ? 0 : (lead >> 5) == 0x6 ? 1 : (lead >> 4) == 0xE ? 2 : (lead >> 3) == 0x1E ? 3 : -1;
    bool ok = more >= 0 && i + static_cast<size_t>(more) < utf8.size();
    char32_t code = more == 0 ? lead : more == 1 ? (lead & 0x1Fu) : more == 2 ? (lead & 0x0Fu) : (lead & 0x07u);
    for (int k = 1; ok && k <= more; ++k) {
      const auto next = static_cast<unsigned char>(utf8[i + static_cast<size_t>(k)]);
      ok = (next & 0xC0u) == 0x80u;
      code = (code << 6) | (next & 0x3Fu);
    }
    ok = ok && code >= kLeast[more] && code <= 0x10FFFF && !(code >= 0xD800 && code <= 0xDFFF);
    out.push_back(ok ? code : char32_t{0xFFFD});
    i += ok ? static_cast<size_t>(more) + 1 : 1;
  }
  return out;
}

}  // namespace animconv::video
