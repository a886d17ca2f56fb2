#include "language/utterances.h"

#include "core/error.h"
#include "core/json_io.h"

namespace animconv::language {

// The field list once for both directions; "concept" is the JSON key of conceptName.
template <typename J, typename W, typename F>
static void wordFields(J& j, W& w, F&& field) {
  field(j, "text", w.text);
  field(j, "lemma", w.lemma);
  field(j, "concept", w.conceptName);
  field(j, "referent", w.referent);
  field(j, "accent", w.accent);
  field(j, "info", w.info);
  field(j, "focus", w.focus);
  field(j, "status", w.status);
  field(j, "semanticClass", w.semanticClass);
  field(j, "punctuation", w.punctuation);
}

void to_json(Json& j, const Word& w) {
  j = Json::object();
  wordFields(j, w, [](Json& o, const char* key, const auto& v) { o[key] = v; });
}

void from_json(const Json& j, Word& w) {
  wordFields(j, w, [](const Json& o, const char* key, auto& v) {
    if (o.contains(key)) o.at(key).get_to(v);
  });
}

void writeUtterances(const std::filesystem::path& path, const Utterances& u) {
  writeJsonAtomic(path, Json(u));
}

Utterances readUtterances(const std::filesystem::path& path) {
  return readContract<Utterances>(path, "say", "utterances file");
}

}  // namespace animconv::language
