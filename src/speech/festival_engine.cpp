#include "speech/festival_engine.h"

#include <festival.h>
#include <intonation.h>

#include <iconv.h>

#include <algorithm>
#include <cerrno>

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

// A Scheme expression's value as a string (a symbol or a string); "" when it fails.
std::string stringValue(const std::string& expr) {
  if (!eval("(set! animconv_value " + expr + ")")) return "";
  LISP v = siod_get_lval("animconv_value", nullptr);
  return v == NIL ? "" : get_c_string(v);
}

// UTF-8 to ISO-8859-1 (iconv), the coding Festival's voices read; every letter of English and
// Italian is in it.
std::string latin1(const std::string& utf8) {
  iconv_t cd = iconv_open("ISO-8859-1", "UTF-8");
  if (cd == reinterpret_cast<iconv_t>(-1)) throw Error("iconv cannot convert UTF-8 to ISO-8859-1");
  std::string in = utf8, out(utf8.size(), '\0');
  char* src = in.data();
  char* dst = out.data();
  size_t left = in.size(), room = out.size();
  size_t r = iconv(cd, &src, &left, &dst, &room);
  iconv_close(cd);
  if (r == static_cast<size_t>(-1))
    throw InputError("Festival's voices read ISO-8859-1, which cannot write '" + utf8 + "'");
  out.resize(out.size() - room);
  return out;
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

std::vector<std::string> FestivalEngine::phones() {
  std::vector<std::string> out;
  if (!eval("(set! animconv_value (mapcar car (cadr (assoc 'phones (PhoneSet.description '(phones))))))")) return out;
  for (LISP l = siod_get_lval("animconv_value", nullptr); l != NIL; l = cdr(l)) {
    std::string phone = get_c_string(car(l));
    out.push_back(ph_is_silence(phone.c_str()) ? "pau" : phone);
  }
  return out;
}

std::string FestivalEngine::voiceLanguage(const std::string& name) {
  return stringValue("(let ((d (assoc '" + name + " Voice_descriptions)))"
              " (if d (let ((l (assoc 'language (cadr d)))) (if l (cadr l) nil)) nil))");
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
  info.phoneSet = stringValue("(Parameter.get 'PhoneSet)");
  info.semivowels = !stringValue("(car (assoc 'semi (cadr (assoc 'features (PhoneSet.description '(features))))))").empty();
  // The Italian voices bring their own module list (festlex-ifd), the English ones Festival's.
  if (eval("(set! animconv_value (mapcar car (cdr (assoc 'Text UttTypes))))"))
    for (LISP l = siod_get_lval("animconv_value", nullptr); l != NIL; l = cdr(l))
      info.modules.emplace_back(get_c_string(car(l)));
  if (std::find(info.modules.begin(), info.modules.end(), "Int_Targets") == info.modules.end())
    throw Error("the voice '" + name + "' has no Int_Targets module in its Text utterance type");
  return voices_.emplace(name, info).first->second;
}

bool FestivalEngine::analyse(const std::string& text, double durationStretch, FestivalPhrase& out) {
  out = FestivalPhrase{};
  if (!eval("(Parameter.set 'Duration_Stretch " + std::to_string(durationStretch) + ")")) return false;
  // The voice's Text utterance type, stopping after Int_Targets.
  std::string modules;
  for (const auto& m : voices_.at(currentVoice_).modules) {
    modules += " (" + m + " animconv_utt)";
    if (m == "Int_Targets") break;
  }
  if (!eval("(begin (set! animconv_utt (Utterance Text " + schemeString(latin1(text)) + "))" + modules + " t)"))
    return false;
  EST_Utterance* u = currentUtterance();
  if (!u || !u->relation_present("Segment") || !u->relation_present("Token")) return false;

  int index = 0;
  double previousEnd = 0;
  for (EST_Item* s = u->relation("Segment")->head(); s; s = inext(s), ++index) {
    FestivalSegment seg;
    seg.symbol = ph_is_silence(s->S("name")) ? "pau" : s->S("name").str();
    seg.start = previousEnd;
    seg.end = s->F("end");
    previousEnd = seg.end;
    seg.vowel = ffeature(s, "ph_vc").String() == "+";
    // Voiced, for placing tones: vowels and the sonorant consonants (nasals, liquids,
    // approximants), whose F0 is heard; voiced stops and fricatives carry little of it.
    std::string ctype = ffeature(s, "ph_ctype").String().str();
    seg.voiced = seg.vowel || (ffeature(s, "ph_cvox").String() == "+" && (ctype == "n" || ctype == "l" || ctype == "r"));
    if (voices_.at(currentVoice_).semivowels && ffeature(s, "ph_semi").String() == "+") seg.voiced = true;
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
  std::string modules;
  bool after = false;
  for (const auto& m : voices_.at(currentVoice_).modules) {
    if (after && m != "Wave_Synth") modules += " (" + m + " animconv_utt)";
    if (m == "Int_Targets") after = true;
  }
  if (!eval("(begin" + modules + " (Wave_Synth animconv_utt) (set! animconv_wave (utt.wave animconv_utt)) t)"))
    throw Error("Festival's Wave_Synth failed");
  EST_Wave* w = wave(siod_get_lval("animconv_wave", nullptr));
  SynthesizedAudio audio;
  audio.sampleRate = w->sample_rate();
  audio.samples.resize(static_cast<size_t>(w->num_samples()));
  for (int i = 0; i < w->num_samples(); ++i) audio.samples[static_cast<size_t>(i)] = w->a_no_check(i, 0);
  return audio;
}

}  // namespace animconv::speech
