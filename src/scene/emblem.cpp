#include "scene/emblem.h"

namespace animconv::scene {

namespace {

Emblem parseEmblem(const JsonNode& e) {
  e.allowOnly({"au", "word", "turn", "at", "duration", "amount", "meaning"});
  Emblem m;
  const JsonNode au = e["au"];
  m.au = au.asNonEmptyString();
  if (m.au.size() < 3 || m.au.rfind("AU", 0) != 0 ||
      m.au.find_first_not_of("0123456789", 2) != std::string::npos)
    au.fail("expected a FACS action unit such as \"AU12\", found '" + m.au + "'");
  m.auPlace = au.place();
  m.amount = e.get("amount", 1.0, 0.0, 1.0);
  m.meaning = e.get("meaning", std::string("emblem"));
  if (auto d = e.find("duration")) m.duration = d->asNumber(0.05, 60);
  if (e.has("at") == e.has("word")) e.fail("expected exactly one of 'at' (seconds) or 'word'");
  if (auto at = e.find("at")) {
    m.at = at->asNumber(0, 1e5);
    if (e.has("turn")) e["turn"].fail("'turn' goes with 'word', not with 'at'");
    return m;
  }
  const JsonNode word = e["word"];
  m.word = word.asNonEmptyString();
  m.wordPlace = word.place();
  if (auto t = e.find("turn")) m.turn = static_cast<int>(t->asInt(0, 100000));
  return m;
}

}  // namespace

std::vector<Emblem> parseEmblems(const JsonNode& list) {
  std::vector<Emblem> out;
  for (const auto& e : list.items()) out.push_back(parseEmblem(e));
  return out;
}

}  // namespace animconv::scene
