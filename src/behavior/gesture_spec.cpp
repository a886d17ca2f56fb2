#include "behavior/gesture_spec.h"

#include <algorithm>
#include <optional>
#include <set>

namespace animconv::behavior {

std::string representationalType(const std::string& semanticClass) {
  if (semanticClass == "concrete") return "iconic";         // "check"
  if (semanticClass == "abstract") return "metaphoric";     // "account"
  if (semanticClass == "spatializeable") return "deictic";  // "this bank"
  return "";
}

bool callsForRepresentation(const speech::Word& w) {
  if ((!w.conceptName && !w.referent) || w.status == "old") return false;
  if (w.status == "hearer-new") return true;  // first mention, new to the hearer
  // A rhematic element that is not a known reference: "help", "withdraw".
  return !w.status && w.info == "rheme" && (w.accent || w.focus);
}

bool isDiscourseNewDefinite(const speech::Word& w) { return w.status == "discourse-new-hearer-old"; }

bool isProminent(const speech::Word& w) { return w.accent || w.focus; }

static std::string conceptOf(const speech::Word& w) { return w.conceptName.value_or(w.referent.value_or(w.text)); }

double anchorVowel(const speech::Phrase& phrase, int word) {
  const speech::Word& w = phrase.words[word];
  // The stroke coincides with the phrase's nuclear stress (§4.2); an accented word of its
  // own keeps its stressed vowel.
  if ((word == phrase.nucleus || !w.accent) && phrase.nuclearStress) return *phrase.nuclearStress;
  if (w.syllables.empty()) return w.start;
  const int s = w.stressedSyllable >= 0 && w.stressedSyllable < static_cast<int>(w.syllables.size())
                    ? w.stressedSyllable
                    : 0;
  return w.syllables[s].vowelStart;
}

namespace {

struct WordCall {
  std::string type;                      // "" when the word calls for nothing
  std::string rule;
  const GesturePrototype* prototype = nullptr;
};

// What one word calls for, before the one-per-phrase rule and grouping.
WordCall wordCall(const speech::Word& w, const GestureDictionary& d) {
  if (callsForRepresentation(w)) {
    const std::string type = representationalType(w.semanticClass);
    const GesturePrototype* p = w.conceptName ? d.find(*w.conceptName) : nullptr;
    if (!type.empty() && p && p->type == type)
      return {type, w.status == "hearer-new" ? "hearer-new reference with " + w.semanticClass + " content"
                                             : "rhematic element with " + w.semanticClass + " content",
              p};
    // New but not representable: a beat where the word is prominent ("a BLANK check"); an
    // unaccented new verb ("do you have") gets nothing.
    if (isProminent(w)) {
      if (!type.empty()) return {"beat", "no gesture in the dictionary represents '" + conceptOf(w) + "'", &d.beat};
      return {"beat", "content that cannot be represented spatially", &d.beat};
    }
  }
  if (isDiscourseNewDefinite(w)) return {"beat", "discourse-new definite reference", &d.beat};
  return {};
}

// The word whose syllable times the gesture: the nucleus, else an accented word, else the first.
int anchorOf(const speech::Phrase& phrase, const std::vector<int>& words) {
  for (int i : words)
    if (i == phrase.nucleus) return i;
  for (int i : words)
    if (phrase.words[i].accent) return i;
  return words.front();
}

bool sameCall(const speech::Word& a, const speech::Word& b, const std::string& type) {
  if (type != "beat") return a.conceptName == b.conceptName;
  // A beat marks a reference once: "fifty dollars" is one reference.
  return (a.referent && a.referent == b.referent) || (a.conceptName && a.conceptName == b.conceptName) ||
         (isDiscourseNewDefinite(a) && isDiscourseNewDefinite(b));
}

// At most one representational gesture per intonational phrase (§4.2): the one on the
// nucleus, else the first accented one, else the first; the others become beats.
void keepOneRepresentational(std::vector<GestureCall>& calls, const speech::Phrase& phrase,
                             const GestureDictionary& d) {
  int keep = -1;
  auto score = [&](const GestureCall& c) {
    if (std::find(c.words.begin(), c.words.end(), phrase.nucleus) != c.words.end()) return 2;
    return phrase.words[c.anchorWord].accent ? 1 : 0;
  };
  for (int i = 0; i < static_cast<int>(calls.size()); ++i) {
    if (calls[i].type == "beat") continue;
    if (keep < 0 || score(calls[i]) > score(calls[keep])) keep = i;
  }
  for (int i = 0; i < static_cast<int>(calls.size()); ++i) {
    if (calls[i].type == "beat" || i == keep) continue;
    calls[i].type = "beat";
    calls[i].prototype = &d.beat;
    calls[i].rule = "a second representational item in the phrase (at most one per phrase)";
  }
}

// "made OUT": the unaccented words next to the accented one that realize the same concept
// go with its gesture.
void extendOverConcept(GestureCall& c, const speech::Phrase& phrase) {
  auto same = [&](int i) {
    return i >= 0 && i < static_cast<int>(phrase.words.size()) && phrase.words[i].conceptName == c.conceptName;
  };
  while (same(c.words.front() - 1)) c.words.insert(c.words.begin(), c.words.front() - 1);
  while (same(c.words.back() + 1)) c.words.push_back(c.words.back() + 1);
}

}  // namespace

// A third party present, referred to for the first time in the turn: a deictic toward them.
static std::optional<WordCall> thirdPartyCall(const speech::Turn& turn, const speech::Word& w,
                                              const std::map<std::string, GesturePrototype>* pointing,
                                              std::set<std::string>& pointedAt) {
  if (!pointing || !w.referent || *w.referent == turn.speaker || *w.referent == turn.addressee) return std::nullopt;
  const auto it = pointing->find(*w.referent);
  if (it == pointing->end() || !pointedAt.insert(*w.referent).second) return std::nullopt;
  return WordCall{"deictic", "reference to " + *w.referent + ", a third party present", &it->second};
}

std::vector<GestureCall> specifyGestures(const speech::Turn& turn, const GestureDictionary& dictionary,
                                         const std::map<std::string, GesturePrototype>* pointing) {
  std::vector<GestureCall> out;
  std::set<std::string> pointedAt;
  for (int p = 0; p < static_cast<int>(turn.phrases.size()); ++p) {
    const speech::Phrase& phrase = turn.phrases[p];
    std::vector<GestureCall> calls;
    for (int w = 0; w < static_cast<int>(phrase.words.size()); ++w) {
      const speech::Word& word = phrase.words[w];
      const std::optional<WordCall> toThirdParty = thirdPartyCall(turn, word, pointing, pointedAt);
      WordCall c = toThirdParty ? *toThirdParty : wordCall(word, dictionary);
      if (c.type.empty()) continue;
      if (!calls.empty() && calls.back().words.back() == w - 1 && calls.back().type == c.type &&
          sameCall(phrase.words[w - 1], word, c.type)) {
        calls.back().words.push_back(w);
        continue;
      }
      GestureCall call;
      call.type = c.type;
      call.conceptName = conceptOf(word);
      call.turn = turn.index;
      call.phrase = p;
      call.words = {w};
      call.prototype = c.prototype;
      call.rule = c.rule;
      calls.push_back(std::move(call));
    }
    for (auto& c : calls) c.anchorWord = anchorOf(phrase, c.words);
    keepOneRepresentational(calls, phrase, dictionary);
    for (auto& c : calls)
      if (c.type == "beat") c.conceptName = conceptOf(phrase.words[c.anchorWord]);
    for (auto& c : calls)
      if (c.type != "beat") extendOverConcept(c, phrase);
    out.insert(out.end(), calls.begin(), calls.end());
  }
  return out;
}

}  // namespace animconv::behavior
