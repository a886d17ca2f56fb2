#include "core/json_io.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_document.h"

namespace animconv {

void writeJsonAtomic(const std::filesystem::path& target, const Json& value) {
  writeFileAtomic(target, value.dump(2) + "\n");
}

std::shared_ptr<const JsonDocument> readJsonDocument(const std::filesystem::path& path, const char* madeByStage) {
  if (!std::filesystem::exists(path)) {
    std::string msg = path.string() + ": no such file";
    if (madeByStage) msg += std::string("; run 'animconv ") + madeByStage + "' first";
    throw InputError(msg);
  }
  return JsonDocument::parseFile(path);
}

Json readJsonFile(const std::filesystem::path& path, const char* madeByStage) {
  return readJsonDocument(path, madeByStage)->json();
}

}  // namespace animconv
