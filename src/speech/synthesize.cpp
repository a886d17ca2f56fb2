#include "speech/synthesize.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/model_files.h"
#include "language/languages.h"
#include "speech/festival_engine.h"
#include "speech/phrase_synthesis.h"
#include "speech/sayable.h"
#include "speech/voice_settings.h"
#include "speech/wav_file.h"

namespace animconv::speech {

namespace {

std::string turnWavName(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "turn-%02d.wav", index);
  return buf;
}

size_t samplesFor(double seconds) {
  return static_cast<size_t>(std::llround(std::max(0.0, seconds) * kSpeechSampleRate));
}

double secondsOf(size_t samples) { return static_cast<double>(samples) / kSpeechSampleRate; }

std::string spokenText(const language::Utterance& u) {
  if (!u.text.empty()) return u.text;
  std::string text;
  for (const auto& p : u.phrases)
    for (const auto& w : p.words) text += (text.empty() ? "" : " ") + w.text + w.punctuation;
  return text;
}

struct SpokenTurn {
  Turn turn;                      // times from the start of `samples`
  std::vector<Pause> pauses;      // inside the turn
  std::vector<int16_t> samples;
};

// One turn: its phrases one after another, each IntonationalPhrase::pauseAfter of silence
// between them (the last phrase's pause is the turn gap's business).
SpokenTurn speakTurn(FestivalEngine& festival, const scene::Scene& scene, const language::Utterance& u,
                     const VoiceSettings& settings) {
  const scene::Agent* agent = scene.findAgent(u.speaker);
  std::string name = turnName(u);
  if (!agent) throw InputError("utterances.json: " + name + ": the scene has no agent '" + u.speaker + "'");
  const VoiceInfo voice = withSettings(festival.useVoice(agent->voice), settings);
  PitchRange range =
      voicePitchRange(voice, agent->personality.get("pitchRange"), agent->personality.get("pitch"));
  double stretch = voice.durationStretch / agent->personality.get("speechRate");
  const BoundaryHeights heights = boundaryHeights(voice.name, settings);

  SpokenTurn out;
  Turn& turn = out.turn;
  static_cast<language::UtteranceHeader&>(turn) = u;
  turn.text = spokenText(u);
  turn.wav = turnWavName(u.index);
  turn.phoneSet = voice.phoneSet;
  for (size_t p = 0; p < u.phrases.size(); ++p) {
    SpokenPhrase sp = speakPhrase(festival, u.phrases[p], range, heights, stretch, kSpeechSampleRate, name);
    double offset = secondsOf(out.samples.size());
    shiftPhrase(sp.phrase, offset);
    for (Phoneme ph : sp.phonemes) turn.phonemes.push_back({ph.symbol, ph.start + offset, ph.end + offset});
    for (Pause pa : sp.pauses) out.pauses.push_back({pa.start + offset, pa.end + offset, u.index, "phrase"});
    out.samples.insert(out.samples.end(), sp.samples.begin(), sp.samples.end());
    turn.phrases.push_back(std::move(sp.phrase));
    if (p + 1 < u.phrases.size() && u.phrases[p].pauseAfter > 0) {
      double start = secondsOf(out.samples.size());
      out.samples.resize(out.samples.size() + samplesFor(u.phrases[p].pauseAfter), 0);
      double end = secondsOf(out.samples.size());
      out.pauses.push_back({start, end, u.index, "phrase"});
      turn.phonemes.push_back({"pau", start, end});
    }
  }
  turn.start = 0;
  turn.end = secondsOf(out.samples.size());
  return out;
}

void shiftTurn(Turn& turn, double dt) {
  turn.start += dt;
  turn.end += dt;
  for (Phrase& p : turn.phrases) shiftPhrase(p, dt);
  for (Phoneme& ph : turn.phonemes) {
    ph.start += dt;
    ph.end += dt;
  }
}

// Every agent's voice is installed and speaks the scene's language, as Festival's own
// description of the voice says (proclaim_voice's `language`).
void checkVoicesLocked(FestivalEngine& festival, const scene::Scene& scene) {
  const std::vector<std::string> installed = festival.installedVoices();
  const language::Language& language = language::languageOf(scene);
  std::string list, speaking;
  for (const auto& v : installed) {
    list += (list.empty() ? "" : ", ") + v;
    if (festival.voiceLanguage(v) == language.festivalName) speaking += (speaking.empty() ? "" : ", ") + v;
  }
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    const std::string& voice = scene.agents[i].voice;
    const std::string at = "/agents/" + std::to_string(i) + "/voice";
    if (std::find(installed.begin(), installed.end(), voice) == installed.end())
      scene.fail(at, "no Festival voice '" + voice + "' is installed; installed voices: " + (list.empty() ? "none" : list));
    const std::string speaks = festival.voiceLanguage(voice);
    if (speaks != language.festivalName)
      scene.fail(at, "the voice '" + voice + "' speaks " + (speaks.empty() ? "a language its description does not name" : speaks) +
                         ", but the scene's language (/language) is " + language.code + "; " + language.name +
                         " voices installed: " + (speaking.empty() ? "none" : speaking));
  }
}

}  // namespace

void checkVoices(const scene::Scene& scene) {
  FestivalEngine& festival = FestivalEngine::instance();
  auto lock = festival.lock();
  checkVoicesLocked(festival, scene);
}

std::map<std::string, std::vector<std::string>> phoneSetsOf(const scene::Scene& scene) {
  FestivalEngine& festival = FestivalEngine::instance();
  auto lock = festival.lock();
  checkVoicesLocked(festival, scene);
  std::map<std::string, std::vector<std::string>> sets;
  for (const auto& a : scene.agents) {
    const VoiceInfo& v = festival.useVoice(a.voice);
    if (!sets.count(v.phoneSet)) sets[v.phoneSet] = festival.phones();
  }
  return sets;
}

Timeline synthesize(const scene::Scene& scene, const language::Utterances& utterances,
                    const std::filesystem::path& outDir) {
  checkSayable(utterances);
  FestivalEngine& festival = FestivalEngine::instance();
  auto lock = festival.lock();
  // Every voice is checked before any turn is spoken.
  checkVoicesLocked(festival, scene);
  for (const auto& a : scene.agents) festival.useVoice(a.voice);
  const auto settings = loadVoiceSettings(findModelFile(scene.file, "voices.json"));

  Timeline timeline;
  timeline.scene = utterances.scene.empty() ? scene.name : utterances.scene;
  timeline.language = utterances.language;
  timeline.sampleRate = kSpeechSampleRate;
  std::vector<int16_t> all;
  std::vector<std::vector<int16_t>> turnAudio;
  for (size_t i = 0; i < utterances.turns.size(); ++i) {
    SpokenTurn st = speakTurn(festival, scene, utterances.turns[i], settings);
    if (i > 0) {  // the gap between turns (scene.speech.turnGap)
      double start = secondsOf(all.size());
      all.resize(all.size() + samplesFor(scene.speech.turnGap), 0);
      timeline.pauses.push_back({start, secondsOf(all.size()), -1, "turn"});
    }
    double offset = secondsOf(all.size());
    shiftTurn(st.turn, offset);
    for (Pause p : st.pauses) timeline.pauses.push_back({p.start + offset, p.end + offset, p.turn, p.kind});
    all.insert(all.end(), st.samples.begin(), st.samples.end());
    timeline.turns.push_back(std::move(st.turn));
    turnAudio.push_back(std::move(st.samples));
  }
  timeline.duration = secondsOf(all.size());

  for (size_t i = 0; i < turnAudio.size(); ++i)
    writeWav(outDir / timeline.turns[i].wav, turnAudio[i], kSpeechSampleRate);
  writeWav(outDir / timeline.wav, all, kSpeechSampleRate);
  writeTimeline(outDir / "speech.json", timeline);
  return timeline;
}

}  // namespace animconv::speech
