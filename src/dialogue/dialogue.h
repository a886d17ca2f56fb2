#pragma once
// Data contract plan -> say (dialogue.json): the turns of the planned conversation, each a
// dialogue act with its logical content, and the changes in the agents' minds that the acts
// and the agents' actions caused (§4.1). The text is not here: `animconv say` realizes it.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/json_document.h"
#include "core/json_fields.h"
#include "scene/scene.h"
#include "scene/world.h"

namespace animconv::dialogue {

using scene::Atom;

// Logical content, a small tree. Kinds:
//   query     atoms (a conjunction) and `types` of its ?variables: "do you have a blank check"
//   answer    polarity, parts[0] the query, `binding` of its variables, `atoms` the evidence
//             ("the account contains eighty dollars"); `known` false for "I do not know"
//   achieve   agent brings about atoms[0]: "get fifty dollars", "get the check made out to you"
//   do        agent performs `action` with `arguments`: "withdraw fifty dollars for you"
//   help      agent helps: parts[0] an achieve
//   can       parts[0] a do (the agent can do it)
//   wait-for  agent waits for parts[0], the other's do
//   sequence  parts in order, "X and then Y"
//   cannot    parts[0] (a help or achieve) cannot be done
struct Content {
  std::string kind;
  std::string agent;
  std::vector<Atom> atoms;
  std::map<std::string, std::string> types;
  std::map<std::string, std::string> binding;
  std::string action;
  std::map<std::string, std::string> arguments;
  bool polarity = true;
  bool known = true;
  std::vector<Content> parts;
};

// What changed in a mind: "adopt-goal" (with `helping` when the goal is another's),
// "achieve-goal", "drop-goal", "perform" (an action done, between turns), "believe" (a
// belief an act gave the agent: afterTurn is that act's turn).
struct Event {
  int afterTurn = -1;          // -1: before the first turn
  std::string type;
  std::string agent;
  Atom atom;
  std::string action;
  std::map<std::string, std::string> arguments;
  std::string helping;
};

// The contract's words, read back strictly (readDialogue).
inline const std::vector<std::string> kDialogueActs = {"ask", "answer", "request", "propose", "accept", "inform"};
inline const std::vector<std::string> kContentKinds = {"query", "answer", "achieve", "do",       "help",
                                                       "can",   "wait-for", "sequence", "cannot", "accept"};
inline const std::vector<std::string> kEventTypes = {"adopt-goal", "achieve-goal", "drop-goal", "perform", "believe"};
inline const std::vector<std::string> kOutcomes = {"goals-achieved", "goal-abandoned"};

// Dialogue acts (§4.1): ask, answer, request, propose, accept, inform.
// Who says the turn to whom, and the dialogue act it performs (§4.1). The later contracts
// keep it as the plan made it: language::Utterance and speech::Turn embed it.
struct TurnHeader {
  int index = 0;
  std::string speaker;
  std::string addressee;
  std::string act;
};

struct Turn : TurnHeader {
  Content content;
};

struct Dialogue {
  std::string scene;
  std::vector<Turn> turns;
  std::vector<Event> events;
  std::string outcome;         // "goals-achieved", "goal-abandoned"
};

// Empty members are left out of dialogue.json so it stays readable; an answer always says
// its polarity and whether it is known.
constexpr auto jsonFields(const Content*) {
  constexpr auto kOmit = JsonRule::OmitEmpty;
  using C = Content;
  auto isAnswer = [](const C& c) { return c.kind == "answer"; };
  return std::tuple{jsonField("kind", &C::kind, JsonRule::Required), jsonField("agent", &C::agent, kOmit),
                    jsonField("atoms", &C::atoms, kOmit), jsonField("types", &C::types, kOmit),
                    jsonField("binding", &C::binding, kOmit), jsonField("action", &C::action, kOmit),
                    jsonField("arguments", &C::arguments, kOmit), jsonFieldIf("polarity", &C::polarity, isAnswer),
                    jsonFieldIf("known", &C::known, isAnswer), jsonField("parts", &C::parts, kOmit)};
}
constexpr auto jsonFields(const Event*) {
  constexpr auto kOmit = JsonRule::OmitEmpty;
  using E = Event;
  return std::tuple{jsonField("afterTurn", &E::afterTurn), jsonField("type", &E::type, JsonRule::Required),
                    jsonField("agent", &E::agent), jsonField("atom", &E::atom, kOmit),
                    jsonField("action", &E::action, kOmit), jsonField("arguments", &E::arguments, kOmit),
                    jsonField("helping", &E::helping, kOmit)};
}
constexpr auto jsonFields(const TurnHeader*) {
  constexpr auto kRequired = JsonRule::Required;
  using H = TurnHeader;
  return std::tuple{jsonField("index", &H::index, kRequired), jsonField("speaker", &H::speaker, kRequired),
                    jsonField("addressee", &H::addressee, kRequired), jsonField("act", &H::act, kRequired)};
}
constexpr auto jsonFields(const Turn*) {
  return std::tuple{jsonBase<TurnHeader>(), jsonField("content", &Turn::content, JsonRule::Required)};
}
constexpr auto jsonFields(const Dialogue*) {
  return std::tuple{jsonField("scene", &Dialogue::scene), jsonField("turns", &Dialogue::turns),
                    jsonField("events", &Dialogue::events), jsonField("outcome", &Dialogue::outcome)};
}

void writeDialogue(const std::filesystem::path& path, const Dialogue& d);

// Reads dialogue.json strictly (core/json_strict.h): a missing or unknown field, a value of
// the wrong type, a word outside the vocabularies above, a turn out of order, an event after
// no turn or a speaker who is not an agent of `scene` (when given) is a located Error. A
// missing file names 'animconv plan'.
Dialogue readDialogue(const std::filesystem::path& path, const scene::Scene* scene = nullptr);
Dialogue parseDialogue(const JsonNode& root, const scene::Scene* scene = nullptr);

}  // namespace animconv::dialogue
