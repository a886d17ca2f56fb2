#include "speech/timeline.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::speech {

// The field list once for both directions; "concept" is the JSON key of conceptName.
template <typename J, typename W, typename F>
static void wordFields(J& j, W& w, F&& field) {
  field(j, "text", w.text);
  field(j, "lemma", w.lemma);
  field(j, "concept", w.conceptName);
  field(j, "referent", w.referent);
  field(j, "accent", w.accent);
  field(j, "info", w.info);
  field(j, "focus", w.focus);
  field(j, "status", w.status);
  field(j, "semanticClass", w.semanticClass);
  field(j, "start", w.start);
  field(j, "end", w.end);
  field(j, "stressedSyllable", w.stressedSyllable);
  field(j, "accentPeak", w.accentPeak);
  field(j, "syllables", w.syllables);
}

void to_json(Json& j, const Word& w) {
  j = Json::object();
  wordFields(j, w, [](Json& o, const char* key, const auto& v) { o[key] = v; });
}

void from_json(const Json& j, Word& w) {
  wordFields(j, w, [](const Json& o, const char* key, auto& v) {
    if (o.contains(key)) o.at(key).get_to(v);
  });
}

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
