#include "dialogue/dialogue_acts.h"

namespace animconv::dialogue {

Content achieveContent(const std::string& agent, const Atom& state) {
  Content c;
  c.kind = "achieve";
  c.agent = agent;
  c.atoms = {state};
  return c;
}

Content doContent(const Step& s) {
  Content c;
  c.kind = "do";
  c.agent = s.actor();
  c.action = s.action->name;
  c.arguments = s.arguments();
  return c;
}

Content wrap(const std::string& kind, Content inner, const std::string& agent) {
  Content c;
  c.kind = kind;
  c.agent = agent;
  c.parts = {std::move(inner)};
  return c;
}

Turn makeTurn(const Mind& m, const std::string& act, Content content, const std::string& addressee) {
  Turn t;
  t.speaker = m.self;
  t.addressee = addressee;
  t.act = act;
  t.content = std::move(content);
  return t;
}

}  // namespace animconv::dialogue
