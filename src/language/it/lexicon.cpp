#include "language/it/lexicon.h"

#include <algorithm>
#include <vector>

#include "core/error.h"

namespace animconv::language::it {

namespace {

scene::LexicalForms verbForms(const std::string& infinitive, std::vector<std::string> present,
                              const std::string& complement, std::vector<std::string> subjunctive = {}) {
  scene::LexicalForms f;
  f.words["verb"] = infinitive;
  if (!complement.empty()) f.words["complement"] = complement;
  f.paradigms["present"] = std::move(present);
  if (!subjunctive.empty()) f.paradigms["subjunctive"] = std::move(subjunctive);
  return f;
}

// The Italian of scene/world_parse.cpp's addDialogueConcepts: "help me get" is "aiutarmi a
// ottenere", "wait for you to" is "aspettare che".
const scene::LexicalForms* grammarConcept(const std::string& name) {
  static const std::map<std::string, scene::LexicalForms> kConcepts = {
      {"help", verbForms("aiutare", {"aiuto", "aiuti", "aiuta", "aiutiamo", "aiutate", "aiutano"}, "a",
                         {"aiuti", "aiuti", "aiuti", "aiutiamo", "aiutiate", "aiutino"})},
      {"get", verbForms("ottenere", {"ottengo", "ottieni", "ottiene", "otteniamo", "ottenete", "ottengono"}, "",
                        {"ottenga", "ottenga", "ottenga", "otteniamo", "otteniate", "ottengano"})},
      {"wait-for", verbForms("aspettare", {"aspetto", "aspetti", "aspetta", "aspettiamo", "aspettate", "aspettano"}, "che",
                             {"aspetti", "aspetti", "aspetti", "aspettiamo", "aspettiate", "aspettino"})},
  };
  auto it = kConcepts.find(name);
  return it == kConcepts.end() ? nullptr : &it->second;
}

const std::vector<std::string> kKeys = {"noun",    "plural",      "gender",      "feminine", "femininePlural",
                                        "verb",    "present",     "subjunctive", "participle", "complement",
                                        "adjective", "position",  "invariable",  "words"};

void checkEntry(const scene::Scene& scene, const std::string& name, const scene::LexicalEntry& e,
                const scene::LexicalForms& f) {
  const std::string at = "/world/lexicon/" + name + "/it";
  auto need = [&](const std::string& key, const std::string& what) {
    if (f.form(key).empty()) scene.fail(at, "an Italian " + what + " needs its '" + key + "'");
  };
  auto paradigm = [&](const std::string& key) {
    const auto* p = f.paradigm(key);
    if (p && p->size() != 6)
      scene.fail(at + "/" + key, "expected the six persons (io, tu, lui/Lei, noi, voi, loro), found " +
                                     std::to_string(p->size()));
  };
  for (const auto& [key, value] : f.words)
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      scene.fail(at + "/" + key, "unknown field '" + key + "' of an Italian entry");
  for (const auto& [key, value] : f.paradigms)
    if (key != "present" && key != "subjunctive") scene.fail(at + "/" + key, "expected a word, not a list");
  if (!e.form("noun").empty()) {
    need("noun", "noun");
    need("plural", "noun");
    const std::string g = f.form("gender");
    if (g != "m" && g != "f")
      scene.fail(g.empty() ? at : at + "/gender", "an Italian noun needs a gender: \"m\" or \"f\"");
  }
  if (!e.form("verb").empty()) {
    need("verb", "verb");
    if (!f.paradigm("present")) scene.fail(at, "an Italian verb needs its 'present': the six persons");
    if (!e.form("participle").empty()) need("participle", "verb said in the passive");
  }
  paradigm("present");
  paradigm("subjunctive");
  if (!e.form("adjective").empty()) need("adjective", "adjective");
  const std::string position = f.form("position");
  if (!position.empty() && position != "before" && position != "after")
    scene.fail(at + "/position", "expected \"before\" or \"after\" the noun");
  if (!e.form("words").empty()) need("words", "expression");
}

}  // namespace

const scene::LexicalForms& italianForms(const scene::World& world, const std::string& conceptName) {
  const scene::LexicalEntry& e = world.entry(conceptName);
  if (const scene::LexicalForms* f = e.in("it")) return *f;
  if (const scene::LexicalForms* f = grammarConcept(conceptName)) return *f;
  throw Error("the concept '" + conceptName + "' has no Italian words (an \"it\" section in world.lexicon)");
}

void checkLexicon(const scene::Scene& scene) {
  for (const auto& [name, entry] : scene.world.lexicon) {
    if (const scene::LexicalForms* f = entry.in("it")) {
      checkEntry(scene, name, entry, *f);
      continue;
    }
    if (grammarConcept(name)) continue;
    scene.fail("/world/lexicon/" + name,
               "the scene's language is Italian (/language), but the concept '" + name +
                   "' has no Italian words; add an \"it\" section (docs/dialogue.md, \"Adding a language\")");
  }
}

}  // namespace animconv::language::it
