#pragma once
// Variants of scenes/bank.json's world built in the test: the same planner must follow them.
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "dialogue/plan_dialogue.h"
#include "language/realize.h"
#include "scene/scene.h"

namespace animconv::test {

inline nlohmann::json bankJson() {
  std::ifstream in("scenes/bank.json");
  std::stringstream ss;
  ss << in.rdbuf();
  return nlohmann::json::parse(ss.str());
}

inline scene::Scene bankWith(const std::function<void(nlohmann::json&)>& edit, const std::string& name = "bank-variant") {
  nlohmann::json j = bankJson();
  edit(j);
  return scene::loadSceneText(j.dump(2), name + ".json");
}

// "Speaker: text" lines of the whole planned and realized dialogue.
inline std::string dialogueText(const scene::Scene& s) {
  return language::transcript(language::realize(s, dialogue::planDialogue(s)));
}

}  // namespace animconv::test
