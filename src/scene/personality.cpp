#include "scene/personality.h"

#include "core/json_document.h"

namespace animconv::scene {

// Later stages add their parameters here, with a sentence for scenes/README.md.
const std::vector<PersonalityParameter>& personalityParameters() {
  static const std::vector<PersonalityParameter> table = {
      {"browRaiseOnAccent", 0.5, 0, 1,
       "probability of a brow raise (AU1+AU2) on each pitch accent; 1 for a persuasive speaker (§4.9)"},
      {"blinkRate", 15, 0, 60, "manipulator blinks per minute, to wet the eyes (§4.6)"},
      {"pitchRange", 1, 0.2, 3, "scales the speaker's F0 excursions for accents and boundaries"},
      {"pitch", 1, 0.5, 2,
       "the speaker's register relative to the voice's own: multiplies its baseline and topline, so two agents "
       "with one voice sound apart"},
      {"speechRate", 1, 0.5, 2, "speaking rate relative to the voice's own"},
      {"nodAmplitude", 1, 0, 3, "scales head-nod angles"},
      {"gestureRate", 1, 0, 1, "probability that a called-for gesture is performed"},
      {"frownOnPause", 0.3, 0, 1, "probability of a frown (AU4) on a pause after a continuation phrase (L-H%) (§4.9)"},
  };
  return table;
}

static const PersonalityParameter* findParameter(const std::string& name) {
  for (const auto& p : personalityParameters())
    if (name == p.name) return &p;
  return nullptr;
}

double Personality::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it != values_.end()) return it->second;
  const PersonalityParameter* p = findParameter(name);
  if (!p) throw Error("no personality parameter '" + name + "'");
  return p->defaultValue;
}

void Personality::set(const std::string& name, double value) {
  if (!findParameter(name)) throw Error("no personality parameter '" + name + "'");
  values_[name] = value;
}

Personality Personality::parse(const JsonNode& node) {
  Personality out;
  for (const auto& [key, value] : node.members()) {
    const PersonalityParameter* p = findParameter(key);
    if (!p) {
      std::string list;
      for (const auto& q : personalityParameters()) list += (list.empty() ? "" : ", ") + std::string(q.name);
      value.fail("unknown personality parameter '" + key + "'; expected one of: " + list);
    }
    out.values_[key] = value.asNumber(p->min, p->max);
  }
  return out;
}

}  // namespace animconv::scene
