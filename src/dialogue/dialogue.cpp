#include "dialogue/dialogue.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::dialogue {

namespace {
// Empty members are left out so dialogue.json stays readable.
template <typename T>
void put(Json& j, const char* key, const T& v) {
  if constexpr (std::is_same_v<T, bool>) j[key] = v;
  else if (!v.empty()) j[key] = v;
}
template <typename T>
void take(const Json& j, const char* key, T& v) {
  if (j.contains(key)) j.at(key).get_to(v);
}
}  // namespace

void to_json(Json& j, const Content& c) {
  j = Json::object();
  j["kind"] = c.kind;
  put(j, "agent", c.agent);
  put(j, "atoms", c.atoms);
  put(j, "types", c.types);
  put(j, "binding", c.binding);
  put(j, "action", c.action);
  put(j, "arguments", c.arguments);
  if (c.kind == "answer") {
    j["polarity"] = c.polarity;
    j["known"] = c.known;
  }
  put(j, "parts", c.parts);
}

void from_json(const Json& j, Content& c) {
  j.at("kind").get_to(c.kind);
  take(j, "agent", c.agent);
  take(j, "atoms", c.atoms);
  take(j, "types", c.types);
  take(j, "binding", c.binding);
  take(j, "action", c.action);
  take(j, "arguments", c.arguments);
  take(j, "polarity", c.polarity);
  take(j, "known", c.known);
  take(j, "parts", c.parts);
}

void to_json(Json& j, const Event& e) {
  j = Json::object();
  j["afterTurn"] = e.afterTurn;
  j["type"] = e.type;
  j["agent"] = e.agent;
  put(j, "atom", e.atom);
  put(j, "action", e.action);
  put(j, "arguments", e.arguments);
  put(j, "helping", e.helping);
}

void from_json(const Json& j, Event& e) {
  take(j, "afterTurn", e.afterTurn);
  j.at("type").get_to(e.type);
  take(j, "agent", e.agent);
  take(j, "atom", e.atom);
  take(j, "action", e.action);
  take(j, "arguments", e.arguments);
  take(j, "helping", e.helping);
}

void to_json(Json& j, const Turn& t) {
  j = Json{{"index", t.index}, {"speaker", t.speaker}, {"addressee", t.addressee}, {"act", t.act},
           {"content", t.content}};
}

void from_json(const Json& j, Turn& t) {
  j.at("index").get_to(t.index);
  j.at("speaker").get_to(t.speaker);
  j.at("addressee").get_to(t.addressee);
  j.at("act").get_to(t.act);
  j.at("content").get_to(t.content);
}

void to_json(Json& j, const Dialogue& d) {
  j = Json{{"scene", d.scene}, {"outcome", d.outcome}, {"turns", d.turns}, {"events", d.events}};
}

void from_json(const Json& j, Dialogue& d) {
  take(j, "scene", d.scene);
  take(j, "outcome", d.outcome);
  take(j, "turns", d.turns);
  take(j, "events", d.events);
}

void writeDialogue(const std::filesystem::path& path, const Dialogue& d) { writeJsonAtomic(path, Json(d)); }

Dialogue readDialogue(const std::filesystem::path& path) {
  return readContract<Dialogue>(path, "plan", "dialogue file");
}

}  // namespace animconv::dialogue
