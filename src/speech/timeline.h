#pragma once
// Data contract speak -> behave, animate, mux (speech.json): the conversation's one clock.
// Every time is in seconds from the start of speech.wav. Phoneme symbols are Festival's
// (the radio/ARPAbet set of kal_diphone and ked_diphone, lower case), "pau" for silence.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_optional.h"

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

struct Word {
  std::string text;
  std::string lemma;
  std::optional<std::string> conceptName;  // JSON "concept"
  std::optional<std::string> referent;
  std::optional<std::string> accent;     // from utterances.json
  std::string info = "rheme";
  bool focus = false;
  std::optional<std::string> status;
  std::string semanticClass = "none";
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

struct Turn {
  int index = 0;
  std::string speaker, addressee, act, mood, text;
  double start = 0, end = 0;
  std::string wav;                       // its own WAV beside speech.wav: "turn-00.wav"
  std::vector<Phrase> phrases;
  std::vector<Phoneme> phonemes;         // every phoneme of the turn in order, "pau" for its pauses
};

struct Timeline {
  std::string scene;
  int sampleRate = 16000;
  double duration = 0;                   // of speech.wav
  std::string wav = "speech.wav";
  std::vector<Turn> turns;
  std::vector<Pause> pauses;
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Phoneme, symbol, start, end)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Syllable, start, end, stressed, vowelStart, vowelEnd, phonemes)
void to_json(nlohmann::json& j, const Word& w);
void from_json(const nlohmann::json& j, Word& w);
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Phrase, boundary, start, end, nucleus, nuclearStress, words)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Pause, start, end, turn, kind)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Turn, index, speaker, addressee, act, mood, text, start, end,
                                                wav, phrases, phonemes)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Timeline, scene, sampleRate, duration, wav, turns, pauses)

void writeTimeline(const std::filesystem::path& path, const Timeline& t);
Timeline readTimeline(const std::filesystem::path& path);  // error names 'animconv speak'

// A phoneme with where it sits, for consumers that walk the speech phoneme by phoneme
// (the gaze net is entered at every phoneme, §4.10).
struct PhonemeRef {
  const Phoneme* phoneme;
  int turn, phrase, word, syllable;
};
std::vector<PhonemeRef> phonemesOf(const Turn& turn);

}  // namespace animconv::speech
