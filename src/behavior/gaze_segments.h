#pragma once
// What the gaze net sees at each phoneme (§4.8): the speech timeline cut into the segments
// the nodes' conditions refer to. "A beginning of a turn is defined as all the phonemes
// between the first one and the first accented segment"; "end of turn is defined as all
// the phonemes between the last accented segment and the last phonemes". A node is entered
// at the first phoneme of its segment, so each segment gives its node one chance to act.
#include <string>
#include <vector>

#include "speech/timeline.h"

namespace animconv::behavior {

inline constexpr double kShortTurn = 1.5;  // seconds: a shorter turn brings mutual gaze (§4.7)

struct GazeEvent {
  double time = 0, end = 0;
  int turn = -1;                         // index into Timeline::turns
  std::string speaker, listener;         // listener: the turn's addressee
  std::string nextSpeaker;               // the next turn's speaker; empty after the last turn
  std::string symbol;                    // the phoneme, or "pau" for a within-turn pause
  std::string word;                      // the word it belongs to, for the trace
  bool withinTurnPause = false;          // feedback: a grammatical pause inside the turn
  bool turnStart = false;                // the turn's first phoneme
  bool shortTurn = false;                // planning: first phoneme of a turn under 1.5 s
  bool beginningOfTurn = false;          // planning: first phoneme before the first accent
  bool accent = false;                   // comment: first phoneme of an accented syllable
  bool question = false;                 // comment: first phoneme of a question's last syllable
  bool answer = false;                   // comment: an answer continues after its first accent
  bool endOfTurn = false;                // control: first phoneme of the last accented syllable
};

std::vector<GazeEvent> gazeEvents(const speech::Timeline& t);

}  // namespace animconv::behavior
