#pragma once
// A small conversation built by hand on the speech clock: Gilbert asks "Do you have a blank
// check?", George answers "Yes, I do.", with a gesture, facial actions, gaze and a nod.
#include "behavior/score.h"
#include "speech/timeline.h"

namespace animconv::test {

inline speech::Word word(const std::string& text, double start, double end, std::optional<std::string> accent = {}) {
  speech::Word w;
  w.text = text;
  w.lemma = text;
  w.start = start;
  w.end = end;
  w.accent = accent;
  if (accent) w.accentPeak = (start + end) / 2;
  return w;
}

// One intonational phrase spoken from its first word's start to its last word's end.
inline speech::Phrase spokenPhrase(std::string boundary, std::vector<speech::Word> words, int nucleus) {
  speech::Phrase p;
  p.boundary = std::move(boundary);
  p.start = words.front().start;
  p.end = words.back().end;
  p.nucleus = nucleus;
  p.words = std::move(words);
  return p;
}

// A turn of one phrase, timed by it.
inline speech::Turn spokenTurn(int index, std::string speaker, std::string addressee, std::string text,
                               speech::Phrase phrase) {
  speech::Turn t;
  t.index = index;
  t.speaker = std::move(speaker);
  t.addressee = std::move(addressee);
  t.text = std::move(text);
  t.start = phrase.start;
  t.end = phrase.end;
  t.phrases = {std::move(phrase)};
  return t;
}

inline speech::Timeline handMadeTimeline() {
  speech::Timeline t;
  t.scene = "bank";
  t.duration = 3.0;
  t.turns = {spokenTurn(0, "Gilbert", "George", "Do you have a blank check?",
                        spokenPhrase("H-H%",
                                     {word("do", 0.1, 0.25), word("you", 0.25, 0.4), word("have", 0.4, 0.6),
                                      word("a", 0.6, 0.7), word("blank", 0.7, 1.0), word("check", 1.0, 1.5, "H*")},
                                     5)),
             spokenTurn(1, "George", "Gilbert", "Yes, I do.",
                        spokenPhrase("L-L%", {word("yes", 1.9, 2.2, "H*"), word("i", 2.3, 2.5), word("do", 2.5, 2.8)},
                                     -1))};
  return t;
}

inline behavior::Score handMadeScore() {
  behavior::Score s;
  s.scene = "bank";
  s.duration = 3.0;
  behavior::AgentScore gilbert;
  gilbert.agent = "Gilbert";
  behavior::Gesture g;
  g.id = "g-00";
  g.type = "iconic";
  g.conceptName = "check";
  g.hands = "both";
  g.phases = {0.5, 0.8, 0.9, 1.05, 1.3, 1.5, 1.9};
  gilbert.gestures = {g};
  gilbert.face = {{"AU1", "conversational-signal", 1.0, 1.1, 1.4, 1.5, 1, "accent on 'check'"},
                  {"AU2", "conversational-signal", 1.0, 1.1, 1.4, 1.5, 1, "accent on 'check'"},
                  {"AU45", "punctuator", 1.5, 1.55, 1.6, 1.65, 1, "pause after turn 0"}};
  gilbert.gaze = {{0.1, 0.3, "away-left", {0, 0, 0}, "beginning-of-turn", ""},
                  {1.2, 0.3, "other", {0, 0, 0}, "end-of-turn", ""}};
  behavior::AgentScore george;
  george.agent = "George";
  george.gaze = {{0.0, 0.3, "other", {0, 0, 0}, "listener", ""}};
  behavior::HeadMove nod;
  nod.start = 1.9;
  nod.end = 2.3;
  nod.cycles = 2;
  nod.node = "accent";
  george.head = {nod};
  s.agents = {gilbert, george};
  return s;
}

}  // namespace animconv::test
