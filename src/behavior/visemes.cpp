#include "behavior/visemes.h"

#include <algorithm>

#include "core/json_document.h"

namespace animconv::behavior {

VisemeTable VisemeTable::load(const std::filesystem::path& file) {
  auto doc = JsonDocument::parseFile(file);
  return parse(doc->root());
}

VisemeTable VisemeTable::parse(const JsonNode& root) {
  root.allowOnly({"description", "visemes", "phonemes"});
  VisemeTable t;
  t.file_ = root.loc().file;
  for (const auto& [name, v] : root["visemes"].members()) {
    if (std::find(kVisemes.begin(), kVisemes.end(), name) == kVisemes.end())
      v.fail("unknown viseme '" + name + "'; expected one of A, B, C, D, E, F, G, H, X");
    v.allowOnly({"meaning", "openness", "rounded"});
    t.visemes_[name] = {v["openness"].asNumber(0, 1), v.getBool("rounded", false)};
  }
  for (const auto& name : kVisemes)
    if (!t.visemes_.count(name)) root["visemes"].fail("missing viseme '" + name + "'");
  for (const auto& [symbol, p] : root["phonemes"].members()) {
    p.allowOnly({"viseme", "deformability", "maxOpen"});
    PhonemeShape s;
    s.viseme = p["viseme"].asEnum(kVisemes);
    s.deformability = p["deformability"].asNumber(0, 1);
    s.maxOpen = p.get("maxOpen", 1.0, 0.0, 1.0);
    t.phonemes_[symbol] = s;
  }
  return t;
}

const PhonemeShape& VisemeTable::shapeOf(const std::string& phoneme) const {
  auto it = phonemes_.find(phoneme);
  if (it == phonemes_.end())
    throw Error(file_ + ": no viseme for the phoneme '" + phoneme + "' (add it to the phonemes table)");
  return it->second;
}

const VisemeInfo& VisemeTable::viseme(const std::string& name) const { return visemes_.at(name); }

}  // namespace animconv::behavior
