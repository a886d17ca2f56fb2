#include "speech/timeline.h"

#include "core/error.h"
#include "core/json_io.h"
#include "core/json_strict.h"
#include "language/utterances.h"

namespace animconv::speech {

void writeTimeline(const std::filesystem::path& path, const Timeline& t) {
  writeJsonAtomic(path, Json(t));
}

namespace {

constexpr double kSlack = 1e-6;  // seconds: rounding in what speak wrote

// A file name beside speech.json: no folder, nothing that leaves the run folder.
void checkWavName(const JsonNode& n) {
  const std::string name = n.asString();
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == ".." ||
      name.size() < 5 || name.compare(name.size() - 4, 4, ".wav") != 0)
    n.fail("expected the name of a .wav file beside speech.json, found '" + name + "'");
}

// start <= end, both within [0, duration].
void checkSpan(const JsonNode& n, double start, double end, double duration) {
  if (start < -kSlack) n["start"].fail("expected a time from 0 s on");
  if (end < start - kSlack) n["end"].fail("expected a time at or after its start, " + std::to_string(start) + " s");
  if (end > duration + 1e-3) n["end"].fail("expected a time within the speech's duration, " + std::to_string(duration) + " s");
}

void checkWord(const JsonNode& wn, const Word& w, double duration) {
  language::checkWordInformation(wn);
  checkSpan(wn, w.start, w.end, duration);
  if (w.syllables.empty()) wn["syllables"].fail("expected at least one syllable");
  wn["stressedSyllable"].asInt(-1, static_cast<int64_t>(w.syllables.size()) - 1);
  const JsonNode syllables = wn["syllables"];
  for (size_t s = 0; s < w.syllables.size(); ++s) {
    const Syllable& sy = w.syllables[s];
    const JsonNode sn = syllables.at(s);
    checkSpan(sn, sy.start, sy.end, duration);
    if (sy.vowelEnd < sy.vowelStart - kSlack) sn["vowelEnd"].fail("expected a time at or after vowelStart");
    if (sy.phonemes.empty()) sn["phonemes"].fail("expected at least one phoneme");
    const JsonNode phonemes = sn["phonemes"];
    for (size_t p = 0; p < sy.phonemes.size(); ++p) {
      const JsonNode pn = phonemes.at(p);
      if (sy.phonemes[p].symbol.empty()) pn["symbol"].fail("expected a phoneme symbol");
      checkSpan(pn, sy.phonemes[p].start, sy.phonemes[p].end, duration);
    }
  }
}

void checkTurn(const JsonNode& tn, const Turn& turn, size_t index, double duration, const scene::Scene* scene) {
  if (turn.index != static_cast<int>(index)) tn["index"].fail("expected " + std::to_string(index) + ", the turn's place in the list");
  language::checkTurnHeader(tn, scene);
  checkSpan(tn, turn.start, turn.end, duration);
  checkWavName(tn["wav"]);
  if (turn.phrases.empty()) tn["phrases"].fail("expected at least one intonational phrase: the turn says nothing");
  const JsonNode phrases = tn["phrases"];
  for (size_t p = 0; p < turn.phrases.size(); ++p) {
    const Phrase& phrase = turn.phrases[p];
    const JsonNode pn = phrases.at(p);
    pn["boundary"].asEnum(language::kBoundaryTones);
    checkSpan(pn, phrase.start, phrase.end, duration);
    if (phrase.words.empty()) pn["words"].fail("expected at least one word");
    pn["nucleus"].asInt(-1, static_cast<int64_t>(phrase.words.size()) - 1);
    if (phrase.nuclearStress && (*phrase.nuclearStress < -kSlack || *phrase.nuclearStress > duration + 1e-3))
      pn["nuclearStress"].fail("expected a time within the speech");
    const JsonNode words = pn["words"];
    for (size_t w = 0; w < phrase.words.size(); ++w) checkWord(words.at(w), phrase.words[w], duration);
  }
  const JsonNode phonemes = tn["phonemes"];
  for (size_t p = 0; p < turn.phonemes.size(); ++p) {
    const JsonNode pn = phonemes.at(p);
    if (turn.phonemes[p].symbol.empty()) pn["symbol"].fail("expected a phoneme symbol");
    checkSpan(pn, turn.phonemes[p].start, turn.phonemes[p].end, duration);
  }
}

}  // namespace

Timeline parseTimeline(const JsonNode& root, const scene::Scene* scene) {
  const Timeline t = readStrict<Timeline>(root);
  root["sampleRate"].asInt(8000, 192000);
  root["duration"].asNumber(0, 1e5);
  checkWavName(root["wav"]);
  const JsonNode turns = root["turns"];
  for (size_t i = 0; i < t.turns.size(); ++i) checkTurn(turns.at(i), t.turns[i], i, t.duration, scene);
  const JsonNode pauses = root["pauses"];
  for (size_t i = 0; i < t.pauses.size(); ++i) {
    const JsonNode pn = pauses.at(i);
    checkSpan(pn, t.pauses[i].start, t.pauses[i].end, t.duration);
    pn["turn"].asInt(-1, static_cast<int64_t>(t.turns.size()) - 1);
    pn["kind"].asEnum(kPauseKinds);
  }
  return t;
}

Timeline readTimeline(const std::filesystem::path& path, const scene::Scene* scene) {
  const auto doc = readJsonDocument(path, "speak");
  return parseTimeline(doc->root(), scene);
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
