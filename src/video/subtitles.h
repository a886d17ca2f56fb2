#pragma once
// bank.srt: the conversation's words as SubRip subtitles, one cue per turn ("Gilbert: Do you
// have a blank check?"), timed to the turn on the speech clock. A turn too long to read in
// two lines is cut into cues at its intonational phrase boundaries, each timed to its phrases.
#include <string>
#include <vector>

#include "speech/timeline.h"

namespace animconv::video {

struct SubtitleCue {
  double start = 0, end = 0;
  std::string speaker;
  std::string text;               // lines joined by '\n'
};

constexpr size_t kSubtitleLineLength = 42;  // characters: the usual subtitle line
constexpr size_t kSubtitleLines = 2;

// The cues of the whole conversation, on the speech clock.
std::vector<SubtitleCue> subtitleCues(const speech::Timeline& timeline);

// Greedy word wrap at kSubtitleLineLength.
std::vector<std::string> wrapSubtitleLines(const std::string& text, size_t width = kSubtitleLineLength);

// SRT for the clip [clipStart, clipEnd) of the speech clock, times counted from clipStart
// (the MP4's zero); cues outside the clip are left out, cues across its edges cut.
std::string srtText(const std::vector<SubtitleCue>& cues, double clipStart, double clipEnd);

// "00:01:02,345"
std::string srtTimestamp(double seconds);

}  // namespace animconv::video
