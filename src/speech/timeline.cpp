#include "speech/timeline.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::speech {

void writeTimeline(const std::filesystem::path& path, const Timeline& t) {
  writeJsonAtomic(path, Json(t));
}

Timeline readTimeline(const std::filesystem::path& path) {
  return readContract<Timeline>(path, "speak", "speech timeline");
}

std::vector<PhonemeRef> phonemesOf(const Turn& turn) {
  std::vector<PhonemeRef> out;
  for (size_t p = 0; p < turn.phrases.size(); ++p)
    for (size_t w = 0; w < turn.phrases[p].words.size(); ++w) {
      const auto& word = turn.phrases[p].words[w];
      for (size_t s = 0; s < word.syllables.size(); ++s)
        for (const auto& ph : word.syllables[s].phonemes)
          out.push_back({&ph, turn.index, static_cast<int>(p), static_cast<int>(w), static_cast<int>(s)});
    }
  return out;
}

}  // namespace animconv::speech
