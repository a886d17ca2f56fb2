#include "behavior/visemes.h"

#include <algorithm>

#include "core/json_document.h"

namespace animconv::behavior {

namespace {
// Where a phone set's table is in visemes.json.
std::string tableKey(const std::string& phoneSet) { return phoneSet == "radio" ? "phonemes" : "phoneSets." + phoneSet; }
}  // namespace

VisemeTable VisemeTable::load(const std::filesystem::path& file) {
  return parse(JsonDocument::parseFile(file)->root());
}

VisemeTable VisemeTable::parse(const JsonNode& root) {
  root.allowOnly({"description", "visemes", "phonemes", "phoneSets"});
  VisemeTable t;
  t.place_ = root.place();
  for (const auto& [name, v] : root["visemes"].members()) {
    if (std::find(kVisemes.begin(), kVisemes.end(), name) == kVisemes.end())
      v.fail("unknown viseme '" + name + "'; expected one of A, B, C, D, E, F, G, H, X");
    v.allowOnly({"meaning", "openness", "rounded"});
    t.visemes_[name] = {v["openness"].asNumber(0, 1), v.getBool("rounded", false)};
  }
  for (const auto& name : kVisemes)
    if (!t.visemes_.count(name)) root["visemes"].fail("missing viseme '" + name + "'");
  auto phonemes = [](const JsonNode& table) {
    std::map<std::string, PhonemeShape> out;
    for (const auto& [symbol, p] : table.members()) {
      p.allowOnly({"viseme", "deformability", "maxOpen"});
      PhonemeShape s;
      s.viseme = p["viseme"].asEnum(kVisemes);
      s.deformability = p["deformability"].asNumber(0, 1);
      s.maxOpen = p.get("maxOpen", 1.0, 0.0, 1.0);
      out[symbol] = s;
    }
    // The timeline's silence, whatever the phone set calls its own (speech.json).
    if (!out.count("pau")) table.fail("missing the silence 'pau'");
    return out;
  };
  t.phonemeSets_["radio"] = phonemes(root["phonemes"]);
  t.tablePlaces_.emplace("radio", root["phonemes"].place());
  if (auto sets = root.find("phoneSets"))
    for (const auto& [name, table] : sets->members()) {
      if (name == "radio") table.fail("radio is the 'phonemes' table");
      t.phonemeSets_[name] = phonemes(table);
      t.tablePlaces_.emplace(name, table.place());
    }
  return t;
}

VisemeTable VisemeTable::forPhoneSet(const std::string& phoneSet) const {
  if (!phonemeSets_.count(phoneSet)) {
    std::string known;
    for (const auto& [name, table] : phonemeSets_) known += (known.empty() ? "" : ", ") + name;
    place_.fail("no phoneme table for Festival's phone set '" + phoneSet + "' (known: " + known +
                "; add it under phoneSets)");
  }
  VisemeTable t = *this;
  t.phoneSet_ = phoneSet;
  return t;
}

void VisemeTable::checkCovers(const std::string& phoneSet, const std::vector<std::string>& phones) const {
  const VisemeTable t = forPhoneSet(phoneSet);
  for (const auto& p : phones) t.shapeOf(p);
}

const PhonemeShape& VisemeTable::shapeOf(const std::string& phoneme) const {
  const auto& table = phonemes();
  auto it = table.find(phoneme);
  if (it == table.end())
    tablePlaces_.at(phoneSet_).fail("no viseme for the " + phoneSet_ + " phoneme '" + phoneme + "' (add it to the " +
                                    tableKey(phoneSet_) + " table)");
  return it->second;
}

const VisemeInfo& VisemeTable::viseme(const std::string& name) const { return visemes_.at(name); }

}  // namespace animconv::behavior
