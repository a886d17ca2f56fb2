#include "core/model_files.h"

#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace animconv {

std::filesystem::path findModelFile(const std::filesystem::path& sceneFile, const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("ANIMCONV_MODELS")) candidates.push_back(fs::path(env) / name);
  candidates.push_back(fs::path("models") / name);
  if (!sceneFile.empty()) candidates.push_back(sceneFile.parent_path() / ".." / "models" / name);
  for (const auto& c : candidates)
    if (fs::is_regular_file(c)) return c;
  throw InputError("models/" + name + ": not found (looked in $ANIMCONV_MODELS, ./models and the scene's ../models)");
}

}  // namespace animconv
