#include "video/score_picture.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/atomic_file.h"
#include "video/score_canvas.h"

namespace animconv::video {
namespace {

// fontconfig names (video/score_canvas.h): fonts-dejavu-core, which scripts/setup installs.
constexpr const char* kFont = "DejaVu Sans";
constexpr const char* kBoldFont = "DejaVu Sans:bold";
constexpr Rgb kInk{0.1f, 0.1f, 0.1f};
constexpr Rgb kGrid{0.88f, 0.88f, 0.88f};
constexpr Rgb kShade{0.96f, 0.96f, 0.96f};
constexpr int kTitleHeight = 30, kAxisHeight = 24, kBandHeader = 22, kRowGap = 4;

int rowHeight(const ScoreRow& row, const ScorePictureStyle& s) { return row.lanes * s.laneHeight + kRowGap; }

int pictureHeight(const ScoreLayout& layout, const ScorePictureStyle& s) {
  int h = kTitleHeight + kAxisHeight;
  for (const auto& band : layout.bands) {
    h += kBandHeader;
    for (const auto& row : band.rows) h += rowHeight(row, s);
  }
  return h + kAxisHeight;
}

struct Canvas {
  std::optional<ScoreCanvas> img;
  ScorePictureStyle style;
  double pps = 0;

  int x(double t) const { return style.labelWidth + 10 + static_cast<int>(std::lround(t * pps)); }
  int width() const { return img->width(); }

  void box(int x0, int y0, int x1, int y1, Rgb c, bool fill = true) {
    if (x1 <= x0) x1 = x0 + 1;
    img->box(x0, y0, x1 - 1, y1 - 1, c, fill);
  }
  void text(int x0, int baseline, const std::string& s, Rgb c, ScoreCanvas::Clip clip = {}, int size = 0,
            const char* font = kFont) {
    img->text(x0, baseline, s, c, clip, size ? size : style.fontSize, font);
  }
};

// Seconds along the top and the bottom, with a faint line across the bands every second.
void drawAxis(Canvas& c, double duration, int top, int bottom) {
  const int step = c.pps >= 40 ? 1 : c.pps >= 15 ? 5 : 10;
  for (int s = 0; s <= static_cast<int>(std::floor(duration)); s += step) {
    const int x = c.x(s);
    c.box(x, top + kAxisHeight, x + 1, bottom - kAxisHeight, kGrid);
    c.box(x, top + kAxisHeight - 6, x + 1, top + kAxisHeight, kInk);
    c.text(x + 2, top + kAxisHeight - 8, fmt::format("{} s", s), kInk);
    c.box(x, bottom - kAxisHeight, x + 1, bottom - kAxisHeight + 6, kInk);
    c.text(x + 2, bottom - 4, fmt::format("{} s", s), kInk);
  }
  c.box(c.x(0), top + kAxisHeight - 1, c.x(duration) + 1, top + kAxisHeight, kInk);
  c.box(c.x(0), bottom - kAxisHeight, c.x(duration) + 1, bottom - kAxisHeight + 1, kInk);
}

// A label runs from its mark to the next labelled mark of the same lane, and is cut there.
int labelEnd(const ScoreRow& row, size_t i, const Canvas& c) {
  int end = c.width();
  const auto& m = row.marks[i];
  for (size_t j = 0; j < row.marks.size(); ++j) {
    const auto& n = row.marks[j];
    if (j != i && n.lane == m.lane && !n.label.empty() && (n.start > m.start || (n.start == m.start && j > i)))
      end = std::min(end, c.x(n.start));
  }
  return end;
}

void drawRowBackground(Canvas& c, const ScoreRow& row, int top, bool shaded) {
  if (shaded) c.box(0, top, c.width(), top + rowHeight(row, c.style), kShade);
  c.text(12, top + c.style.laneHeight - 5, row.title, kInk);
}

void drawRowMarks(Canvas& c, const ScoreRow& row, int top) {
  auto laneTop = [&](const ScoreMark& m) { return top + m.lane * c.style.laneHeight + 2; };
  for (const auto& m : row.marks) {  // every box first, so no box hides a label
    const int y0 = laneTop(m), y1 = y0 + c.style.laneHeight - 3;
    const int x0 = c.x(m.start);
    if (m.start == m.end)
      c.box(x0, y0, x0 + 2, y1, m.color);
    else
      c.box(x0, y0, std::max(c.x(m.end), x0 + 1), y1, m.color, !m.outline);
  }
  for (size_t i = 0; i < row.marks.size(); ++i) {
    const auto& m = row.marks[i];
    if (m.label.empty()) continue;
    const int y0 = laneTop(m), y1 = y0 + c.style.laneHeight - 3;
    const bool point = m.start == m.end;
    const bool dark = !point && !m.outline && m.color[0] + m.color[1] + m.color[2] < 1.2f;
    const int tx = c.x(m.start) + (point ? 4 : 2);
    const ScoreCanvas::Clip clip{tx, std::max(tx + 1, labelEnd(row, i, c) - 1), y0, y1 + 1};
    c.text(tx, y1 - 3, m.label, dark ? Rgb{1, 1, 1} : (point ? m.color : kInk), clip);
  }
}

}  // namespace

void requireScoreFonts() {
  ScoreCanvas::requireFont(kFont);
  ScoreCanvas::requireFont(kBoldFont);
}

void writeScorePicture(const std::filesystem::path& png, const ScoreLayout& layout,
                       const ScorePictureStyle& style) {
  Canvas c;
  c.style = style;
  const double duration = std::max(layout.duration, 0.1);
  const int room = style.maxWidth - style.labelWidth - 30;
  c.pps = std::min(style.pixelsPerSecond, room / duration);
  const int height = pictureHeight(layout, style);
  c.img.emplace(c.x(duration) + 20, height);

  c.text(12, 20, fmt::format("score of '{}': {:.2f} s", layout.scene, layout.duration), kInk, {}, 15, kBoldFont);
  // Backgrounds, then the axis's grid, then the marks over both.
  for (int pass = 0; pass < 2; ++pass) {
    int y = kTitleHeight + kAxisHeight;
    for (const auto& band : layout.bands) {
      if (pass == 0) {
        c.box(0, y, c.width(), y + kBandHeader, {0.25f, 0.3f, 0.4f});
        c.text(12, y + kBandHeader - 6, band.agent, {1, 1, 1}, {}, 13, kBoldFont);
      }
      y += kBandHeader;
      bool shaded = false;
      for (const auto& row : band.rows) {
        if (pass == 0)
          drawRowBackground(c, row, y, shaded);
        else
          drawRowMarks(c, row, y);
        y += rowHeight(row, style);
        shaded = !shaded;
      }
    }
    if (pass == 0) drawAxis(c, layout.duration, kTitleHeight, height);
  }

  // Encoded in memory and written by writeFileAtomic, which reports a full disk.
  writeFileAtomic(png, c.img->png());
}

}  // namespace animconv::video
