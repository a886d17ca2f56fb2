#pragma once
// Festival through its C++ API. Festival keeps all of its state (the Scheme heap, the
// current voice, parameters, loaded diphone databases) in globals and is not thread-safe,
// so the whole program talks to it through this one object, initialized once; callers hold
// its lock for as long as they use it.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace animconv::speech {

// One Segment of Festival's utterance, with where it sits in SylStructure.
struct FestivalSegment {
  std::string symbol;      // Festival's phone name ("pau" for silence)
  double start = 0, end = 0;
  bool vowel = false;      // ph_vc
  bool voiced = false;     // a vowel or a voiced sonorant consonant (ph_cvox, ph_ctype n/l/r)
  int syllable = -1;       // index in FestivalPhrase::syllables; -1 for pau
};

struct FestivalSyllable {
  bool stressed = false;   // Festival's lexical stress
  int token = -1;          // which input token (word of the phrase) it belongs to
  std::vector<int> segments;
};

// A phrase analysed by Festival up to and including Int_Targets: its timing.
struct FestivalPhrase {
  std::vector<FestivalSegment> segments;    // the Segment relation, in order
  std::vector<FestivalSyllable> syllables;  // in order
  std::vector<int> wordsPerToken;           // Festival words made from each input token
};

struct F0Target {
  double time = 0;  // seconds from the start of Festival's utterance
  double f0 = 0;    // Hz
};

struct VoiceInfo {
  std::string name;
  double f0Mean = 105, f0Std = 14;   // the voice's int_lr_params target_f0_mean/std
  double durationStretch = 1;        // the voice's own Duration_Stretch
  std::string phoneSet = "radio";    // Festival's phone set: the key of the lips' phone table
  std::vector<std::string> modules;  // the voice's own Text utterance type, in order
  bool semivowels = false;           // its phone set marks semivowels (Italian j, w)
};

struct SynthesizedAudio {
  std::vector<int16_t> samples;
  int sampleRate = 16000;
};

class FestivalEngine {
 public:
  static FestivalEngine& instance();  // festival_initialize on first use
  std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }

  std::vector<std::string> installedVoices();
  // The language an installed voice speaks as its description says ("english", "italian"),
  // without loading it; "" when the description does not say.
  std::string voiceLanguage(const std::string& name);
  // The phones of the current voice's phone set, its silences named "pau" as the timeline does.
  std::vector<std::string> phones();
  // Makes `name` the current voice; an unknown name is an InputError naming the installed ones.
  const VoiceInfo& useVoice(const std::string& name);

  // Runs the current voice's text-to-speech modules through Int_Targets on `text` (UTF-8
  // words separated by spaces, no punctuation; sent to Festival in ISO-8859-1, the coding of
  // its voices). Silences of the voice's phone set come back as "pau". Returns false when
  // Festival fails; a character outside ISO-8859-1 is an InputError.
  bool analyse(const std::string& text, double durationStretch, FestivalPhrase& out);
  // Replaces the analysed utterance's Target points with `targets` (in time order) and runs
  // the voice's modules after Int_Targets (Italian MAP_segments renames diphones the voice
  // lacks), then Wave_Synth.
  SynthesizedAudio speak(const std::vector<F0Target>& targets);

 private:
  FestivalEngine();
  std::mutex mutex_;
  std::string currentVoice_;
  std::map<std::string, VoiceInfo> voices_;
};

}  // namespace animconv::speech
