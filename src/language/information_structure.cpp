// Theme and rheme, focus and discourse status (§4.1, §4.2), after Steedman [36], Prevost &
// Steedman [31] and Prince [32]. Each rule is one function applied in order.
#include "language/turn_plan.h"

namespace animconv::language {

namespace {

bool isWordOfContent(const Token& t) {
  return t.kind == TokenKind::Content || t.kind == TokenKind::Number || t.kind == TokenKind::Pronoun;
}

// The theme is what the turn takes up from the discourse, the rheme what it adds [31]. A
// question or a request adds all of itself; other acts take up the given material as theme.
void themeIsGivenMaterial(TurnPlan& plan, const std::string& act) {
  bool allRheme = act == "ask" || act == "request";
  for (auto& p : plan.phrases)
    for (auto& t : p.tokens) {
      if (t.kind == TokenKind::Particle || t.kind == TokenKind::Connective || t.kind == TokenKind::Vocative || allRheme)
        t.word.info = "rheme";
      else if (isWordOfContent(t)) t.word.info = t.given ? "theme" : "rheme";
    }
}

// Function words belong with the content word they lead up to ("the" with "check").
void functionWordsJoinTheirHead(TurnPlan& plan) {
  for (auto& p : plan.phrases) {
    auto& ts = p.tokens;
    for (size_t i = 0; i < ts.size(); ++i) {
      if (ts[i].kind != TokenKind::Function) continue;
      size_t j = i;
      while (j < ts.size() && ts[j].kind == TokenKind::Function) ++j;
      if (j < ts.size()) ts[i].word.info = ts[j].word.info;
      else if (i > 0) ts[i].word.info = ts[i - 1].word.info;
    }
  }
}

// New information in the rheme is in focus; so are the answer and acceptance particles, the
// "then" that orders the plan's steps and the name that calls the addressee. Speaker and hearer,
// said as pronouns, never are.
void rhemeFocusIsNewInformation(TurnPlan& plan) {
  for (auto& p : plan.phrases)
    for (auto& t : p.tokens) {
      if (t.word.info != "rheme") continue;
      if (t.kind == TokenKind::Particle || t.kind == TokenKind::Connective || t.kind == TokenKind::Vocative)
        t.word.focus = true;
      else if ((t.kind == TokenKind::Content || t.kind == TokenKind::Number) && !t.given && t.bearer)
        t.word.focus = true;
    }
}

// Focus on a new object projects to its verb (Selkirk): "do you have a BLANK CHECK", not
// "do you HAVE"; a verb is in focus only when its object is not, or when its complement is
// a clause ("HELP me get ...", "WAIT for you to ...").
void focusProjectsFromTheObject(TurnPlan& plan) {
  for (auto& p : plan.phrases) {
    auto& ts = p.tokens;
    for (size_t i = 0; i < ts.size(); ++i) {
      if (!ts[i].word.focus || ts[i].clausalVerb || ts[i].object < 0) continue;
      for (size_t j = i + ts[i].object; j < i + ts[i].objectEnd && j < ts.size(); ++j)
        if (ts[j].word.focus) {
          ts[i].word.focus = false;
          break;
        }
    }
  }
}

// A theme entity that the previous turn did not speak of, when it spoke of another, stands
// in contrast to it: theme focus ("get the CHECK made out", after "the account contains ...").
void contrastiveThemeFocus(TurnPlan& plan, const DiscourseModel& model) {
  bool previousHadEntities = !model.previousReferents.empty();
  std::set<std::string> seen;  // the contrast is drawn once, at the turn's first mention
  for (auto& p : plan.phrases)
    for (auto& t : p.tokens) {
      // The words of things (with a concept), not an agent's name: agents are no alternatives to them.
      if (t.kind != TokenKind::Content || !t.word.referent || !t.word.conceptName) continue;
      if (!seen.insert(*t.word.referent).second) continue;
      if (t.word.info != "theme" || t.newReferent || (t.word.status && *t.word.status != "old")) continue;
      if (previousHadEntities && !model.previousReferents.count(*t.word.referent)) t.word.focus = true;
    }
}

// Prince [32] for referring words (set by the grammar); for the words of predicates and
// actions the same reading: new at their first mention, old after.
void discourseStatusOfConcepts(TurnPlan& plan) {
  for (auto& p : plan.phrases)
    for (auto& t : p.tokens)
      if (t.kind == TokenKind::Content && t.word.conceptName && !t.word.status)
        t.word.status = t.given ? "old" : "hearer-new";
}

}  // namespace

void assignInformationStructure(TurnPlan& plan, const std::string& act, const DiscourseModel& model) {
  themeIsGivenMaterial(plan, act);
  functionWordsJoinTheirHead(plan);
  rhemeFocusIsNewInformation(plan);
  focusProjectsFromTheObject(plan);
  contrastiveThemeFocus(plan, model);
  discourseStatusOfConcepts(plan);
}

}  // namespace animconv::language
