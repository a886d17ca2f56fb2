#include "direction/cut_points.h"

#include <algorithm>
#include <cmath>

#include "core/time.h"

namespace animconv::direction {

bool insideWord(const speech::Timeline& timeline, double t) {
  for (const auto& turn : timeline.turns)
    for (const auto& phrase : turn.phrases)
      for (const auto& word : phrase.words)
        if (t > word.start && t < word.end) return true;
  return false;
}

int64_t cutFrameIn(const speech::Pause& pause, const speech::Timeline& timeline, double fps) {
  // The frames whose instants lie in the pause, nearest its middle first; a pause shorter
  // than a frame offers the frame nearest its middle, which is within a frame of it.
  const double middle = 0.5 * (pause.start + pause.end);
  const auto nearest = static_cast<int64_t>(std::llround(middle * fps));
  for (int64_t step = 0; step <= static_cast<int64_t>(std::ceil((pause.end - pause.start) * fps)) + 1; ++step)
    for (int64_t f : {nearest - step, nearest + step}) {
      const double t = frameTime(f, fps);
      const double slack = 1.0 / fps;
      if (f < 1 || t < pause.start - slack || t > pause.end + slack) continue;
      if (!insideWord(timeline, t) && !insideWord(timeline, frameTime(f - 1, fps))) return f;
    }
  return -1;
}

std::vector<CutPoint> cutPoints(const speech::Timeline& timeline, double fps, int64_t frameCount) {
  std::vector<CutPoint> cuts;
  auto turnAfter = [&](double t) -> int {
    for (const auto& turn : timeline.turns)
      if (turn.end > t) return turn.index;
    return timeline.turns.empty() ? -1 : timeline.turns.back().index;
  };
  auto add = [&](int64_t frame, bool turnBoundary) {
    CutPoint c;
    c.frame = frame;
    c.time = frameTime(frame, fps);
    c.turnBoundary = turnBoundary;
    c.turn = turnAfter(c.time);
    for (const auto& turn : timeline.turns)
      if (turn.index == c.turn) c.speaker = turn.speaker, c.addressee = turn.addressee;
    cuts.push_back(std::move(c));
  };
  add(0, true);
  for (const auto& pause : timeline.pauses) {
    const int64_t f = cutFrameIn(pause, timeline, fps);
    if (f <= cuts.back().frame || f >= frameCount) continue;
    add(f, pause.kind == "turn");
  }
  return cuts;
}

}  // namespace animconv::direction
