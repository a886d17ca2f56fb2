#include "dialogue/dialogue.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::dialogue {

void writeDialogue(const std::filesystem::path& path, const Dialogue& d) { writeJsonAtomic(path, Json(d)); }

Dialogue readDialogue(const std::filesystem::path& path) {
  return readContract<Dialogue>(path, "plan", "dialogue file");
}

}  // namespace animconv::dialogue
