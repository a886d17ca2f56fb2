#pragma once
// Where a cut may fall: inside a pause between turns or between intonational phrases
// (speech.json's pauses), on the frame nearest the pause's middle, never on a frame whose
// instant lies inside a word. A cut point also says who speaks after it, so the idioms know
// the line of interest of the next shot.
#include <cstdint>
#include <string>
#include <vector>

#include "speech/timeline.h"

namespace animconv::direction {

struct CutPoint {
  int64_t frame = 0;             // the first frame of a shot that starts here
  double time = 0;               // frame / fps
  bool turnBoundary = false;     // between turns; otherwise between phrases of one turn
  int turn = -1;                 // the turn spoken next (the last turn once speech is over)
  std::string speaker, addressee;
};

// The opening (frame 0, before the first turn) and every usable pause, in time order.
// Frames at or past `frameCount` are left out.
std::vector<CutPoint> cutPoints(const speech::Timeline& timeline, double fps, int64_t frameCount);

// The frame a cut in `pause` takes, or -1 when the pause holds no frame outside a word.
int64_t cutFrameIn(const speech::Pause& pause, const speech::Timeline& timeline, double fps);

// Whether frame f's instant lies strictly inside a spoken word.
bool insideWord(const speech::Timeline& timeline, double t);

}  // namespace animconv::direction
