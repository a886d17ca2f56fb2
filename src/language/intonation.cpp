// Pitch accents, nuclear stress, boundary tones and pauses (§4.1, §4.8), after Prevost &
// Steedman [31]: H* on rheme focus, L+H* on theme focus; L-L% ends statements, H-H% yes/no
// questions, L-H% marks a phrase the turn continues from (a vocative too: "ALICE, will you ...").
#include "language/turn_plan.h"

namespace animconv::language {

namespace {

constexpr double kContinuationPause = 0.25;  // "<pause> And thEn <pause>" (§4.8)
constexpr double kParticlePause = 0.1;       // after "Yes," and "All right," and "Alice,"

void pitchAccentOnFocus(PhrasePlan& p) {
  for (auto& t : p.tokens)
    if (t.word.focus) t.word.accent = t.word.info == "theme" ? "L+H*" : "H*";
}

bool accentable(const Token& t) {
  return (t.kind == TokenKind::Content || t.kind == TokenKind::Number || t.kind == TokenKind::Particle ||
          t.kind == TokenKind::Connective || t.kind == TokenKind::Vocative) && t.bearer;
}

// The nucleus is the phrase's last pitch accent. A phrase with no focus still has one: on
// its last content word, as the default nuclear stress of English falls.
int nuclearStress(PhrasePlan& p) {
  for (int i = static_cast<int>(p.tokens.size()) - 1; i >= 0; --i)
    if (p.tokens[i].word.accent) return i;
  for (int i = static_cast<int>(p.tokens.size()) - 1; i >= 0; --i)
    if (accentable(p.tokens[i])) {
      p.tokens[i].word.accent = "H*";
      return i;
    }
  return -1;
}

// A yes/no question's nucleus in the language's own accent (Prosody::polarQuestionNucleus).
void polarQuestionNucleus(PhrasePlan& p, int nucleus, const std::string& mood, const Prosody& prosody) {
  if (nucleus < 0 || mood != "question" || p.role != PhraseRole::Final || prosody.polarQuestionNucleus.empty()) return;
  p.tokens[static_cast<size_t>(nucleus)].word.accent = prosody.polarQuestionNucleus;
}

std::string boundaryTone(const PhrasePlan& p, const std::string& mood) {
  switch (p.role) {
    case PhraseRole::Particle: return "L-L%";
    case PhraseRole::Vocative:
    case PhraseRole::Continuation:
    case PhraseRole::Connective: return "L-H%";
    case PhraseRole::Final: return mood == "question" ? "H-H%" : "L-L%";
  }
  return "L-L%";
}

double pauseAfter(const PhrasePlan& p, bool last) {
  if (last) return 0;
  if (p.role == PhraseRole::Particle || p.role == PhraseRole::Vocative) return kParticlePause;
  return kContinuationPause;
}

}  // namespace

std::vector<IntonationalPhrase> placeIntonation(TurnPlan& plan, const Prosody& prosody) {
  std::vector<IntonationalPhrase> out;
  for (size_t i = 0; i < plan.phrases.size(); ++i) {
    PhrasePlan& p = plan.phrases[i];
    pitchAccentOnFocus(p);
    IntonationalPhrase ip;
    ip.nucleus = nuclearStress(p);
    polarQuestionNucleus(p, ip.nucleus, plan.mood, prosody);
    ip.boundary = boundaryTone(p, plan.mood);
    ip.pauseAfter = pauseAfter(p, i + 1 == plan.phrases.size());
    for (const Token& t : p.tokens) ip.words.push_back(t.word);
    out.push_back(std::move(ip));
  }
  return out;
}

}  // namespace animconv::language
