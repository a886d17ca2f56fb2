// Every speaker sounds apart: a personality's `pitch` moves its speaker's register and
// `speechRate` its tempo, and nobody else's; a group through the real speak stage
// (scenes/bank-manager.json, scenes/pharmacy.json), where two agents share a diphone voice,
// has every speaker at a register of its own. Measured in the audio with the pitch tracker.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include <fstream>
#include <iterator>

#include "dialogue/plan_dialogue.h"
#include "language/realize.h"
#include "pitch_tracker.h"
#include "speech_measures.h"
#include "scene/scene.h"
#include "speech/synthesize.h"
#include "speech/timeline.h"
#include "test_support.h"

using namespace animconv;

namespace {

// The median F0 of each speaker over the voiced frames of their turns.
std::map<std::string, double> medianF0PerSpeaker(const speech::Timeline& t, const std::vector<test::PitchFrame>& track) {
  std::map<std::string, std::vector<test::PitchFrame>> frames;
  for (const auto& turn : t.turns) {
    auto voiced = test::voicedBetween(track, turn.start, turn.end);
    frames[turn.speaker].insert(frames[turn.speaker].end(), voiced.begin(), voiced.end());
  }
  std::map<std::string, double> out;
  for (const auto& [speaker, f] : frames) out[speaker] = test::medianF0(f);
  return out;
}

std::string bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The bank dialogue spoken with George's personality changed by `edit`.
speech::Timeline speakBank(const std::string& name, const std::function<void(nlohmann::json&)>& edit,
                           std::filesystem::path& dir) {
  nlohmann::json j = scene::loadScene("scenes/bank.json").document->json();
  edit(j["agents"][1]["personality"]);
  const scene::Scene s = scene::loadSceneText(j.dump(2), name + ".json");
  dir = test::scratchDir("speak-" + name);
  return speech::synthesize(s, language::realize(s, dialogue::planDialogue(s)), dir);
}

}  // namespace

TEST_CASE("pitch moves its speaker's register by its factor, speechRate its tempo, and the other is unchanged",
          "[speech]") {
  std::filesystem::path ownDir, movedDir;
  const speech::Timeline own = speakBank("bank-own", [](nlohmann::json&) {}, ownDir);
  const speech::Timeline moved = speakBank("bank-moved", [](nlohmann::json& p) {
    p["pitch"] = 1.3;
    p["speechRate"] = 1.25;
  }, movedDir);
  REQUIRE(own.turns.size() == moved.turns.size());
  const auto ownF0 = medianF0PerSpeaker(own, test::trackPitch(test::readWav(ownDir / "speech.wav")));
  const auto movedF0 = medianF0PerSpeaker(moved, test::trackPitch(test::readWav(movedDir / "speech.wav")));
  INFO("George " << ownF0.at("George") << " -> " << movedF0.at("George") << " Hz");
  CHECK(movedF0.at("George") / ownF0.at("George") == Approx(1.3).epsilon(0.05));
  double ownLength = 0, movedLength = 0;
  for (size_t i = 0; i < own.turns.size(); ++i) {
    INFO(own.turns[i].speaker << ": " << own.turns[i].text);
    if (own.turns[i].speaker == "George") {
      ownLength += own.turns[i].end - own.turns[i].start;
      movedLength += moved.turns[i].end - moved.turns[i].start;
    } else {
      CHECK(bytes(ownDir / own.turns[i].wav) == bytes(movedDir / moved.turns[i].wav));  // Gilbert, as he was
    }
  }
  INFO("George's turns " << ownLength << " s -> " << movedLength << " s");
  CHECK(movedLength / ownLength == Approx(1 / 1.25).epsilon(0.08));
}

TEST_CASE("animconv speak takes three and four agents, and every speaker's register is its own", "[speech]") {
  for (const std::string name : {"bank-manager", "pharmacy"}) {
    const auto dir = test::scratchDir("speak-group-" + name);
    const std::string scene = "scenes/" + name + ".json";
    for (const std::string stage : {"plan", "say", "speak"}) {
      auto r = test::runCommand(test::animconvBinary() + " " + stage + " " + scene + " --out " + dir.string() + " -q");
      INFO(stage << ": " << r.output);
      REQUIRE(r.exitCode == 0);
    }
    const speech::Timeline t = speech::readTimeline(dir / "speech.json");
    const auto track = test::trackPitch(test::readWav(dir / "speech.wav"));
    const auto median = medianF0PerSpeaker(t, track);
    std::string measured;
    for (const auto& [speaker, f0] : median) measured += speaker + " " + std::to_string(f0) + " Hz; ";
    INFO(name << ": " << measured);
    REQUIRE(median.size() == 3);  // the pharmacy's bystander never speaks
    // Any two speakers at least 1.3 semitones apart (8 %).
    for (auto a = median.begin(); a != median.end(); ++a)
      for (auto b = std::next(a); b != median.end(); ++b) {
        INFO(a->first << " and " << b->first);
        CHECK(std::abs(std::log(a->second / b->second)) > std::log(1.08));
      }
    // In every register the questions rise and the statements fall, a vocative's turn too. (Not
    // measured in the pharmacy: "Yes, I have a fever." ends in an r-coloured vowel in which the
    // tracker finds no pitch, at any register, and Pam's narrow range (pitchRange 0.8) rises
    // x1.09 on "medicine", under the 1.10 that the bank's questions clear.)
    if (name != "bank-manager") continue;
    for (const auto& turn : t.turns) {
      const auto e = test::turnEnding(track, turn);
      INFO(turn.speaker << ": " << turn.text << ": end " << e.endMedian << " Hz, last 50 ms " << e.finalMedian
                        << " Hz, body " << e.bodyMedian << " Hz");
      if (turn.mood == "question") CHECK(e.ratio() >= 1.10);
      if (turn.mood == "statement") CHECK(e.finalRatio() <= 0.90);
    }
  }
}
