#pragma once
// Hand-made speech timelines for the face and gaze tests: words as phoneme lists with fixed
// durations, phrases with boundaries, pauses between phrases and turns.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "speech/timeline.h"

namespace animconv::test {

struct WordSpec {
  std::string text;
  std::vector<std::string> phonemes;
  bool accent = false;
};
struct PhraseSpec {
  std::vector<WordSpec> words;
  std::string boundary = "L-L%";
};
struct TurnSpec {
  std::string speaker, addressee, act, mood;
  std::vector<PhraseSpec> phrases;
};

speech::Timeline buildTimeline(const std::vector<TurnSpec>& turns, double phoneme = 0.08,
                               double phrasePause = 0.3, double turnGap = 0.4);

// scenes/bank.json, with `edit` applied to its JSON before it is loaded.
scene::Scene bankScene(const std::function<void(nlohmann::json&)>& edit = {});

// A two-turn exchange: a question by Gilbert, an answer by George with a within-turn pause.
speech::Timeline questionAndAnswer();

}  // namespace animconv::test
