#pragma once
// score.png: the score drawn as the paper draws its examples (Figure 4): one time axis in
// seconds, a band per agent, a row per channel (video/score_layout.h). Its text is in DejaVu
// Sans (Debian's fonts-dejavu-core), drawn by video/score_canvas.h.
#include <filesystem>

#include "video/score_layout.h"

namespace animconv::video {

struct ScorePictureStyle {
  double pixelsPerSecond = 120;
  int maxWidth = 6000;           // longer conversations are drawn compressed in time
  int labelWidth = 120;          // the row titles on the left
  int laneHeight = 18;
  int fontSize = 12;
};

// Throws Error, naming the package, when a font the picture's text is drawn in is not
// installed: `run` and `check` ask before the first stage (cli/preflight.h), not at the mux.
void requireScoreFonts();

// Writes the PNG atomically; throws Error when it cannot.
void writeScorePicture(const std::filesystem::path& png, const ScoreLayout& layout,
                       const ScorePictureStyle& style = {});

}  // namespace animconv::video
