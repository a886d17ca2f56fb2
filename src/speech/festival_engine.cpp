#include "speech/festival_engine.h"

#include <festival.h>
#include <intonation.h>

#include <algorithm>

#include "core/error.h"

namespace animconv::speech {

namespace {

// Festival's Scheme heap, in cells (festival's own default).
constexpr int kHeapSize = 210000;

bool eval(const std::string& expr) { return festival_eval_command(EST_String(expr.c_str())) != 0; }

// A Scheme expression's value as a number; `fallback` when it is not one or fails.
double number(const std::string& expr, double fallback) {
  if (!eval("(set! animconv_value (let ((v " + expr + ")) (if (number? v) v nil)))")) return fallback;
  LISP v = siod_get_lval("animconv_value", nullptr);
  return (v != NIL && FLONUMP(v)) ? get_c_double(v) : fallback;
}

std::string schemeString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

EST_Utterance* currentUtterance() {
  LISP u = siod_get_lval("animconv_utt", nullptr);
  return u == NIL ? nullptr : utterance(u);
}

}  // namespace

FestivalEngine& FestivalEngine::instance() {
  static FestivalEngine engine;
  return engine;
}

FestivalEngine::FestivalEngine() {
  festival_initialize(/*load_init_files=*/1, kHeapSize);
  eval("(set! animconv_utt nil)");
}

std::vector<std::string> FestivalEngine::installedVoices() {
  std::vector<std::string> names;
  if (!eval("(set! animconv_value (voice.list))")) return names;
  for (LISP l = siod_get_lval("animconv_value", nullptr); l != NIL; l = cdr(l))
    names.emplace_back(get_c_string(car(l)));
  std::sort(names.begin(), names.end());
  return names;
}

const VoiceInfo& FestivalEngine::useVoice(const std::string& name) {
  auto known = voices_.find(name);
  if (known != voices_.end() && currentVoice_ == name) return known->second;
  std::vector<std::string> installed = installedVoices();
  if (std::find(installed.begin(), installed.end(), name) == installed.end()) {
    std::string list;
    for (const auto& v : installed) list += (list.empty() ? "" : ", ") + v;
    throw InputError("unknown Festival voice '" + name + "'; installed voices: " +
                     (list.empty() ? "none" : list));
  }
  if (!eval("(voice_" + name + ")")) throw Error("Festival could not load the voice '" + name + "'");
  currentVoice_ = name;
  if (known != voices_.end()) return known->second;
  VoiceInfo info;
  info.name = name;
  info.f0Mean = number("(cadr (assoc 'target_f0_mean int_lr_params))", info.f0Mean);
  info.f0Std = number("(cadr (assoc 'target_f0_std int_lr_params))", info.f0Std);
  info.durationStretch = number("(Parameter.get 'Duration_Stretch)", 1.0);
  return voices_.emplace(name, info).first->second;
}

bool FestivalEngine::analyse(const std::string& text, double durationStretch, FestivalPhrase& out) {
  out = FestivalPhrase{};
  if (!eval("(Parameter.set 'Duration_Stretch " + std::to_string(durationStretch) + ")")) return false;
  // The modules of Festival's Text utterance type (synthesis.scm), stopping after Int_Targets.
  if (!eval("(begin (set! animconv_utt (Utterance Text " + schemeString(text) + "))"
            " (Initialize animconv_utt) (Text animconv_utt) (Token_POS animconv_utt)"
            " (Token animconv_utt) (POS animconv_utt) (Phrasify animconv_utt) (Word animconv_utt)"
            " (Pauses animconv_utt) (Intonation animconv_utt) (PostLex animconv_utt)"
            " (Duration animconv_utt) (Int_Targets animconv_utt) t)"))
    return false;
  EST_Utterance* u = currentUtterance();
  if (!u || !u->relation_present("Segment") || !u->relation_present("Token")) return false;

  int index = 0;
  double previousEnd = 0;
  for (EST_Item* s = u->relation("Segment")->head(); s; s = inext(s), ++index) {
    FestivalSegment seg;
    seg.symbol = s->S("name").str();
    seg.start = previousEnd;
    seg.end = s->F("end");
    previousEnd = seg.end;
    seg.vowel = ffeature(s, "ph_vc").String() == "+";
    // Voiced, for placing tones: vowels and the sonorant consonants (nasals, liquids,
    // approximants), whose F0 is heard; voiced stops and fricatives carry little of it.
    std::string ctype = ffeature(s, "ph_ctype").String().str();
    seg.voiced = seg.vowel || (ffeature(s, "ph_cvox").String() == "+" && (ctype == "n" || ctype == "l" || ctype == "r"));
    s->set("animconv_index", index);
    out.segments.push_back(seg);
  }
  int token = 0;
  for (EST_Item* t = u->relation("Token")->head(); t; t = inext(t), ++token) {
    int words = 0;
    for (EST_Item* w = daughter1(t); w; w = inext(w), ++words)
      for (EST_Item* syl = daughter1(w, "SylStructure"); syl; syl = inext(syl)) {
        FestivalSyllable fs;
        fs.stressed = syl->I("stress", 0) > 0;
        fs.token = token;
        for (EST_Item* seg = daughter1(syl); seg; seg = inext(seg)) {
          int i = seg->I("animconv_index", -1);
          if (i < 0) continue;
          fs.segments.push_back(i);
          out.segments[i].syllable = static_cast<int>(out.syllables.size());
        }
        out.syllables.push_back(std::move(fs));
      }
    out.wordsPerToken.push_back(words);
  }
  return true;
}

SynthesizedAudio FestivalEngine::speak(const std::vector<F0Target>& targets) {
  EST_Utterance* u = currentUtterance();
  if (!u) throw Error("Festival: no analysed utterance to speak");
  // The contour replaces Festival's own: every point Int_Targets made is dropped, and each of
  // ours hangs from the segment it falls in, as Int_Targets' points do.
  EST_Relation* targetRel = u->relation("Target");
  targetRel->clear();
  EST_Item* seg = u->relation("Segment")->head();
  for (const F0Target& t : targets) {
    while (seg && inext(seg) && seg->F("end") < t.time) seg = inext(seg);
    if (!seg) break;
    add_target(u, seg, static_cast<float>(t.time), static_cast<float>(t.f0));
  }
  if (!eval("(begin (Wave_Synth animconv_utt) (set! animconv_wave (utt.wave animconv_utt)) t)"))
    throw Error("Festival's Wave_Synth failed");
  EST_Wave* w = wave(siod_get_lval("animconv_wave", nullptr));
  SynthesizedAudio audio;
  audio.sampleRate = w->sample_rate();
  audio.samples.resize(static_cast<size_t>(w->num_samples()));
  for (int i = 0; i < w->num_samples(); ++i) audio.samples[static_cast<size_t>(i)] = w->a_no_check(i, 0);
  return audio;
}

}  // namespace animconv::speech
