#include "committed_models.h"

#include <map>

namespace animconv::motion::test {

const figure::FigureModel& figureModel(const std::string& name) {
  static std::map<std::string, figure::FigureModel> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, figure::loadFigureModel("models/" + name + ".glb")).first;
  return it->second;
}

}  // namespace animconv::motion::test
