#include "language/utterances.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::language {

void writeUtterances(const std::filesystem::path& path, const Utterances& u) {
  writeJsonAtomic(path, Json(u));
}

Utterances readUtterances(const std::filesystem::path& path) {
  return readContract<Utterances>(path, "say", "utterances file");
}

}  // namespace animconv::language
