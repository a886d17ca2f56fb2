#pragma once
// A JSON file read with the location of every value, so that any stage can report
// "scenes/bank.json:12:7: agents[1].voice: expected a string". nlohmann-json keeps no
// source positions, so a second small pass over the (already valid) text records them.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace animconv {

using Json = nlohmann::json;

class JsonNode;

// Where a value was read, kept beyond its document: a later stage that finds the value wrong
// (an emblem's word no one speaks) reports it at the place the user wrote it.
struct JsonPlace {
  FileLoc loc;
  std::string path;  // "agents[1].emblems[0].word"
  [[noreturn]] void fail(const std::string& message) const;
};

class JsonDocument {
 public:
  // Throws Error at the syntax error's line and column, or for values nested deeper than
  // kMaxDepth (no file of the pipeline comes near it).
  static constexpr int kMaxDepth = 256;
  static std::shared_ptr<const JsonDocument> parseFile(const std::filesystem::path& path);
  static std::shared_ptr<const JsonDocument> parseText(std::string text, std::string fileName);

  const Json& json() const { return json_; }
  const std::string& fileName() const { return fileName_; }
  JsonNode root() const;
  // The value at a JSON pointer ("/agents/1/voice"); the deepest value on its way when the
  // pointer goes further than the document does.
  JsonNode nodeAt(const std::string& pointer) const;
  // Location of the value at a JSON pointer ("/agents/1/voice"); the file alone if unknown.
  FileLoc locate(const std::string& pointer) const;

 private:
  std::string fileName_;
  Json json_;
  std::map<std::string, std::pair<int, int>> locations_;
};

// A value inside a JsonDocument that knows its path; every accessor throws a located
// Error saying what was expected.
class JsonNode {
 public:
  JsonNode(const JsonDocument* doc, const Json* value, std::string pointer, std::string path);

  const Json& json() const { return *value_; }
  const std::string& path() const { return path_; }        // "agents[1].voice"; "" at the root
  const std::string& pointer() const { return pointer_; }  // "/agents/1/voice"
  FileLoc loc() const { return doc_->locate(pointer_); }
  JsonPlace place() const { return {loc(), path_}; }

  bool isNull() const { return value_->is_null(); }
  bool isObject() const { return value_->is_object(); }
  bool isArray() const { return value_->is_array(); }
  bool isString() const { return value_->is_string(); }
  bool isNumber() const { return value_->is_number(); }
  bool isBool() const { return value_->is_boolean(); }

  // Object access. operator[] requires the member; find() returns nullopt when absent.
  bool has(const std::string& key) const;
  JsonNode operator[](const std::string& key) const;
  std::optional<JsonNode> find(const std::string& key) const;
  std::vector<std::pair<std::string, JsonNode>> members() const;  // requires an object
  // Rejects members not in `allowed` ("unknown field 'colour'; expected one of ...").
  void allowOnly(const std::vector<std::string>& allowed) const;

  // Array access (requires an array).
  size_t size() const;
  JsonNode at(size_t i) const;
  std::vector<JsonNode> items() const;

  // Typed values; ranges are inclusive.
  std::string asString() const;
  std::string asNonEmptyString() const;
  std::string asEnum(const std::vector<std::string>& allowed) const;
  double asNumber() const;
  double asNumber(double lo, double hi) const;
  int64_t asInt(int64_t lo, int64_t hi) const;
  bool asBool() const;

  // The same with a default when the member is absent.
  std::string get(const std::string& key, const std::string& fallback) const;
  double get(const std::string& key, double fallback, double lo, double hi) const;
  int64_t getInt(const std::string& key, int64_t fallback, int64_t lo, int64_t hi) const;
  bool getBool(const std::string& key, bool fallback) const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const JsonDocument* doc_;
  const Json* value_;
  std::string pointer_;
  std::string path_;
};

// "a string", "a number", "an object", ... for messages.
std::string describeJsonType(const Json& value);

}  // namespace animconv
