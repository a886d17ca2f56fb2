#include "bank_scene.h"

#include <fstream>
#include <sstream>

namespace animconv::test {

scene::Scene bankScene(const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in("scenes/bank.json");
  std::stringstream text;
  text << in.rdbuf();
  if (!edit) return scene::loadSceneText(text.str(), "scenes/bank.json");
  nlohmann::json j = nlohmann::json::parse(text.str());
  edit(j);
  return scene::loadSceneText(j.dump(2), "test-scene.json");
}

}  // namespace animconv::test
