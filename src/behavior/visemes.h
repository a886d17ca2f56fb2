#pragma once
// The phoneme -> viseme table (models/visemes.json, §4.9); the visemes themselves and their
// morph targets are named in face_vocabulary.h. Phonemes are keyed by Festival's phone set
// (the voice's, recorded in speech.json): "phonemes" is radio, the English voices' set, and
// "phoneSets" holds the others ("italian").
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "behavior/face_vocabulary.h"
#include "core/json_document.h"

namespace animconv::behavior {

struct VisemeInfo {
  double openness = 0;                   // jaw and lip opening, 0 closed .. 1 wide open
  bool rounded = false;                  // lip rounding, which spreads to neighbours (§4.9)
};

// A phoneme's characteristic shape and how far its context may change it (§4.9, [29]).
struct PhonemeShape {
  std::string viseme;
  double deformability = 0;              // 0: keeps its own shape; 1: takes its neighbours'
  double maxOpen = 1;                    // spatial constraint: widest opening it allows
};

class VisemeTable {
 public:
  static VisemeTable load(const std::filesystem::path& file);  // located errors
  static VisemeTable parse(const JsonNode& root);
  // Every phone of the phone set has a shape: an Error at the set's table naming the first that
  // has none.
  void checkCovers(const std::string& phoneSet, const std::vector<std::string>& phones) const;
  // The table with the phonemes of another phone set; an unknown set is an input error naming
  // the known, located at the file's top.
  VisemeTable forPhoneSet(const std::string& phoneSet) const;
  // The shape of a Festival phoneme of the table's phone set; an unknown symbol is an input error
  // naming it, located at the set's table.
  const PhonemeShape& shapeOf(const std::string& phoneme) const;
  const VisemeInfo& viseme(const std::string& name) const;
  const std::map<std::string, PhonemeShape>& phonemes() const { return phonemeSets_.at(phoneSet_); }
  const std::string& phoneSet() const { return phoneSet_; }

 private:
  std::map<std::string, VisemeInfo> visemes_;
  std::map<std::string, std::map<std::string, PhonemeShape>> phonemeSets_;
  std::string phoneSet_ = "radio";
  JsonPlace place_;                               // the file's top
  std::map<std::string, JsonPlace> tablePlaces_;  // each phone set's table in the file
};

}  // namespace animconv::behavior
