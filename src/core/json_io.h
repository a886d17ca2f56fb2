#pragma once
// Reading and writing the pipeline's JSON files. Writes are atomic (core/atomic_file.h)
// and pretty-printed with two spaces so a person can read and diff them.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_document.h"

namespace animconv {

using Json = nlohmann::json;

void writeJsonAtomic(const std::filesystem::path& target, const Json& value);

// Reads a stage's input file; a missing file gets an error saying which stage makes it.
Json readJsonFile(const std::filesystem::path& path, const char* madeByStage = nullptr);

// The same file as a located document (core/json_document.h), for a strict reader.
std::shared_ptr<const JsonDocument> readJsonDocument(const std::filesystem::path& path, const char* madeByStage);

// A stage's data contract read from its file: a missing file names the stage that makes it,
// and a file that is not a `what` (its from_json throws) is one error naming the file.
template <typename T>
T readContract(const std::filesystem::path& path, const char* madeByStage, const char* what) {
  const Json j = readJsonFile(path, madeByStage);
  try {
    return j.get<T>();
  } catch (const Json::exception& e) {
    throw Error(path.string() + ": not a valid " + what + ": " + e.what());
  }
}

}  // namespace animconv
