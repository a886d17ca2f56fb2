#include "video/subtitles.h"

#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <sstream>

namespace animconv::video {
namespace {

std::vector<std::string> splitWords(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

bool fitsOneCue(const std::string& text) {
  return wrapSubtitleLines(text).size() <= kSubtitleLines;
}

// The written words of each phrase: the turn's text (with its capitals and punctuation) when
// its words line up with the phrases' words, the phrases' own words otherwise.
std::vector<std::string> phraseTexts(const speech::Turn& turn) {
  std::vector<std::string> written = splitWords(turn.text);
  size_t spoken = 0;
  for (const auto& p : turn.phrases) spoken += p.words.size();
  std::vector<std::string> out;
  size_t at = 0;
  for (const auto& p : turn.phrases) {
    std::vector<std::string> words;
    for (const auto& w : p.words) words.push_back(written.size() == spoken ? written[at++] : w.text);
    out.push_back(join(words, " "));
  }
  return out;
}

// A long turn: its phrases in the fewest cues that each fit two lines, and of those the
// most even (the longest cue as short as it can be), so a cut falls where the voice breaks.
void cuesOfLongTurn(const speech::Turn& turn, std::vector<SubtitleCue>& cues) {
  const std::vector<std::string> texts = phraseTexts(turn);
  const size_t n = texts.size();
  auto joined = [&](size_t a, size_t b) {
    std::vector<std::string> parts(texts.begin() + static_cast<std::ptrdiff_t>(a), texts.begin() + static_cast<std::ptrdiff_t>(b));
    return join(parts, " ");
  };
  struct Best {
    size_t cues = SIZE_MAX, longest = 0, from = 0;
  };
  std::vector<Best> best(n + 1);
  best[0] = {0, 0, 0};
  for (size_t b = 1; b <= n; ++b)
    for (size_t a = 0; a < b; ++a) {
      const std::string text = turn.speaker + ": " + joined(a, b);
      if (b - a > 1 && !fitsOneCue(text)) continue;  // a single phrase is a cue however long
      const Best candidate{best[a].cues + 1, std::max(best[a].longest, text.size()), a};
      if (candidate.cues < best[b].cues || (candidate.cues == best[b].cues && candidate.longest < best[b].longest))
        best[b] = candidate;
    }
  std::vector<SubtitleCue> reversed;
  for (size_t b = n; b > 0; b = best[b].from) {
    const size_t a = best[b].from;
    reversed.push_back({turn.phrases[a].start, turn.phrases[b - 1].end, turn.speaker, joined(a, b)});
  }
  cues.insert(cues.end(), reversed.rbegin(), reversed.rend());
}

}  // namespace

std::vector<std::string> wrapSubtitleLines(const std::string& text, size_t width) {
  std::vector<std::string> lines;
  std::string line;
  for (const std::string& w : splitWords(text)) {
    if (!line.empty() && line.size() + 1 + w.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + w;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<SubtitleCue> subtitleCues(const speech::Timeline& timeline) {
  std::vector<SubtitleCue> cues;
  for (const auto& turn : timeline.turns) {
    const std::string text = turn.speaker + ": " + turn.text;
    if (fitsOneCue(text) || turn.phrases.size() < 2)
      cues.push_back({turn.start, turn.end, turn.speaker, turn.text});
    else
      cuesOfLongTurn(turn, cues);
  }
  return cues;
}

std::string srtTimestamp(double seconds) {
  const auto ms = static_cast<long long>(std::llround(std::max(0.0, seconds) * 1000));
  return fmt::format("{:02d}:{:02d}:{:02d},{:03d}", ms / 3600000, ms / 60000 % 60, ms / 1000 % 60, ms % 1000);
}

std::string srtText(const std::vector<SubtitleCue>& cues, double clipStart, double clipEnd) {
  std::string out;
  int number = 0;
  for (const auto& cue : cues) {
    const double start = std::max(cue.start, clipStart), end = std::min(cue.end, clipEnd);
    if (end <= start) continue;
    out += fmt::format("{}\n{} --> {}\n{}\n\n", ++number, srtTimestamp(start - clipStart),
                       srtTimestamp(end - clipStart),
                       join(wrapSubtitleLines(cue.speaker + ": " + cue.text), "\n"));
  }
  return out;
}

}  // namespace animconv::video
