#pragma once
// Personality parameters (§4.5, §4.9): named numbers in the scene's `personality` object.
// Each known parameter has a range and a default (personality.cpp's table, documented in
// scenes/README.md); an unknown name is an error, so a typo does not pass silently.
#include <map>
#include <string>
#include <vector>

namespace animconv {
class JsonNode;
}

namespace animconv::scene {

struct PersonalityParameter {
  const char* name;
  double defaultValue;
  double min;
  double max;
  const char* meaning;
};

const std::vector<PersonalityParameter>& personalityParameters();

class Personality {
 public:
  double get(const std::string& name) const;  // the scene's value or the default
  void set(const std::string& name, double value);
  static Personality parse(const JsonNode& node);

 private:
  std::map<std::string, double> values_;
};

}  // namespace animconv::scene
