#pragma once
// Data contract speak -> behave, animate, mux (speech.json): the conversation's one clock.
// Every time is in seconds from the start of speech.wav. Phoneme symbols are Festival's
// (the radio/ARPAbet set of kal_diphone and ked_diphone, lower case), "pau" for silence.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_document.h"
#include "core/json_fields.h"
#include "language/utterances.h"
#include "scene/scene.h"

namespace animconv::speech {

struct Phoneme {
  std::string symbol;                    // "ch", "eh", "k", "pau"
  double start = 0, end = 0;
};

struct Syllable {
  double start = 0, end = 0;
  bool stressed = false;                 // lexical stress
  double vowelStart = 0, vowelEnd = 0;   // the syllable's nucleus
  std::vector<Phoneme> phonemes;
};

// A word of utterances.json (language::PlannedWord: text, concept, accent, information
// structure) with its times.
struct Word : language::PlannedWord {
  double start = 0, end = 0;
  int stressedSyllable = -1;             // index in syllables of the lexically stressed one
  std::optional<double> accentPeak;      // time of the accent's F0 peak (or valley for L*)
  std::vector<Syllable> syllables;
};

struct Phrase {
  std::string boundary;                  // L-L%, H-H%, L-H%
  double start = 0, end = 0;
  int nucleus = -1;                      // index in words
  std::optional<double> nuclearStress;   // vowel onset of the nucleus word's stressed syllable
  std::vector<Word> words;
};

struct Pause {
  double start = 0, end = 0;
  int turn = -1;                         // the turn it is inside; -1 between turns
  std::string kind;                      // "phrase" (within a turn) or "turn" (between turns)
};

// A turn of utterances.json (its header: index, speaker, addressee, act, mood) as spoken.
struct Turn : language::UtteranceHeader {
  std::string text;
  double start = 0, end = 0;
  std::string wav;                       // its own WAV beside speech.wav: "turn-00.wav"
  std::vector<Phrase> phrases;
  std::vector<Phoneme> phonemes;         // every phoneme of the turn in order, "pau" for its pauses
  std::string phoneSet = "radio";        // Festival's phone set the phonemes are of (the voice's)
};

// radio, Festival's English phone set, is the default and is not written.
inline bool isNotRadio(const Turn& t) { return t.phoneSet != "radio"; }

struct Timeline {
  std::string scene;
  std::string language = "en";           // the utterances' (language/languages.h); en is not written
  int sampleRate = 16000;
  double duration = 0;                   // of speech.wav
  std::string wav = "speech.wav";
  std::vector<Turn> turns;
  std::vector<Pause> pauses;
};

inline bool isNotEnglish(const Timeline& t) { return t.language != "en"; }

constexpr auto jsonFields(const Phoneme*) {
  return std::tuple{jsonField("symbol", &Phoneme::symbol), jsonField("start", &Phoneme::start),
                    jsonField("end", &Phoneme::end)};
}
constexpr auto jsonFields(const Syllable*) {
  return std::tuple{jsonField("start", &Syllable::start), jsonField("end", &Syllable::end),
                    jsonField("stressed", &Syllable::stressed), jsonField("vowelStart", &Syllable::vowelStart),
                    jsonField("vowelEnd", &Syllable::vowelEnd), jsonField("phonemes", &Syllable::phonemes)};
}
constexpr auto jsonFields(const Word*) {
  return std::tuple{jsonBase<language::PlannedWord>(), jsonField("start", &Word::start),
                    jsonField("end", &Word::end), jsonField("stressedSyllable", &Word::stressedSyllable),
                    jsonField("accentPeak", &Word::accentPeak), jsonField("syllables", &Word::syllables)};
}
constexpr auto jsonFields(const Phrase*) {
  return std::tuple{jsonField("boundary", &Phrase::boundary), jsonField("start", &Phrase::start),
                    jsonField("end", &Phrase::end), jsonField("nucleus", &Phrase::nucleus),
                    jsonField("nuclearStress", &Phrase::nuclearStress), jsonField("words", &Phrase::words)};
}
constexpr auto jsonFields(const Pause*) {
  return std::tuple{jsonField("start", &Pause::start), jsonField("end", &Pause::end), jsonField("turn", &Pause::turn),
                    jsonField("kind", &Pause::kind)};
}
constexpr auto jsonFields(const Turn*) {
  return std::tuple{jsonBase<language::UtteranceHeader>(), jsonField("text", &Turn::text), jsonField("start", &Turn::start),
                    jsonField("end", &Turn::end), jsonField("wav", &Turn::wav), jsonField("phrases", &Turn::phrases),
                    jsonField("phonemes", &Turn::phonemes), jsonFieldIf("phoneSet", &Turn::phoneSet, isNotRadio)};
}
constexpr auto jsonFields(const Timeline*) {
  return std::tuple{jsonField("scene", &Timeline::scene), jsonFieldIf("language", &Timeline::language, isNotEnglish),
                    jsonField("sampleRate", &Timeline::sampleRate),
                    jsonField("duration", &Timeline::duration), jsonField("wav", &Timeline::wav),
                    jsonField("turns", &Timeline::turns), jsonField("pauses", &Timeline::pauses)};
}

inline const std::vector<std::string> kPauseKinds = {"phrase", "turn"};

void writeTimeline(const std::filesystem::path& path, const Timeline& t);

// Reads speech.json strictly (core/json_strict.h): besides the fields and their types, the
// words' information as in utterances.json, every span from its start to its end inside the
// clip, turns in their place with phrases, words, syllables and phonemes, indices (nucleus,
// stressed syllable, a pause's turn) that point at something, WAV names that stay in the run
// folder, and speakers who are agents of `scene` (when given). A missing file names
// 'animconv speak'.
Timeline readTimeline(const std::filesystem::path& path, const scene::Scene* scene = nullptr);
Timeline parseTimeline(const JsonNode& root, const scene::Scene* scene = nullptr);

// A phoneme with where it sits, for consumers that walk the speech phoneme by phoneme
// (the gaze net is entered at every phoneme, §4.10).
struct PhonemeRef {
  const Phoneme* phoneme;
  int turn, phrase, word, syllable;
};
std::vector<PhonemeRef> phonemesOf(const Turn& turn);

}  // namespace animconv::speech
