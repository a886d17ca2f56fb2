#pragma once
// Reading and writing the pipeline's JSON files. Writes are atomic (core/atomic_file.h)
// and pretty-printed with two spaces so a person can read and diff them.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace animconv {

using Json = nlohmann::json;

void writeJsonAtomic(const std::filesystem::path& target, const Json& value);

// Reads a stage's input file; a missing file gets an error saying which stage makes it.
Json readJsonFile(const std::filesystem::path& path, const char* madeByStage = nullptr);

}  // namespace animconv
