// A group through the real speak stage (scenes/bank-manager.json, scenes/pharmacy.json): every
// speaker sounds apart, measured in the audio with the pitch tracker. Two agents share a diphone
// voice in each scene; their personality's `pitch` sets their registers apart.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "pitch_tracker.h"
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

}  // namespace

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
    const auto median = medianF0PerSpeaker(t, test::trackPitch(test::readWav(dir / "speech.wav")));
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
  }
}
