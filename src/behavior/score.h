#pragma once
// Data contract behave -> animate (score.json): every agent's timed behaviour on the
// speech clock: gestures with their phases (§4.2-4.5), facial actions as FACS action units
// (§4.6, §4.9), lip shapes, gaze shifts and head moves (§4.7-4.10).
//
// Hand positions are symbolic, in the agent's gesture space (§4.5: "chest-high, slightly
// forward, far left"); motion turns them into metres, scaled by the agent's gesture space.
// The words of each vocabulary are listed below, once, for both sides.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/json_optional.h"

namespace animconv::behavior {

// Gesture-space vocabulary (from the gesturer's point of view).
inline const std::vector<std::string> kHeights = {"head", "shoulder", "chest", "abdomen", "belt", "lap"};
inline const std::vector<std::string> kDistances = {"touching", "close", "slightly-forward", "forward", "far"};
inline const std::vector<std::string> kLaterals = {"far-left", "left", "center", "right", "far-right"};
// Wrist directions: one or two of these joined by '-' ("forward-up").
inline const std::vector<std::string> kDirections = {"forward", "back", "up", "down", "left", "right", "in", "out"};

struct HandPose {
  std::string height = "abdomen";
  std::string distance = "slightly-forward";
  std::string lateral = "center";
  std::string fingers = "forward";       // where the fingers point
  std::string palm = "in";               // where the palm faces ("in" = toward the midline)
  std::string handshape = "relaxed";     // a handshape in models/handshapes.json
};

// One pose of the stroke's trajectory; `at` runs from 0 (stroke start) to 1 (stroke end).
struct StrokeKey {
  double at = 0;
  std::optional<HandPose> left, right;
};

struct GesturePhases {                   // seconds on the speech clock (BML sync points)
  double start = 0, ready = 0, strokeStart = 0, stroke = 0, strokeEnd = 0, relax = 0, end = 0;
};

struct WordRef {
  int turn = 0, phrase = 0, word = 0;    // indices into speech.json
  std::string text;
};

struct Gesture {
  std::string id;                        // "g-03"
  std::string type;                      // "iconic", "metaphoric", "deictic", "beat"
  std::string conceptName;               // JSON "concept": "check"
  std::string hands;                     // "left", "right", "both"
  std::vector<WordRef> words;
  std::vector<StrokeKey> trajectory;
  GesturePhases phases;
  bool coarticulated = false;            // goes straight into the next gesture, no relaxation
  bool foreshortened = false;
  bool aborted = false;                  // not performed (too little time)
  std::string reason;                    // why it was co-articulated, foreshortened or aborted
  std::optional<std::string> superimposedOn;  // a beat over a running gesture: its id
};

struct FacialAction {
  std::string au;                        // FACS: "AU1", "AU2", "AU4", "AU45", ...
  std::string group;                     // "conversational-signal", "punctuator", "manipulator", "emblem"
  double start = 0, attackPeak = 0, relax = 0, end = 0;
  double amount = 1;                     // 0..1
  std::string reason;                    // "accent on 'check'", "pause after turn 1", ...
};

// Lip shapes sampled at the frame rate after coarticulation and smoothing (§4.9).
struct LipKey {
  double time = 0;
  std::string viseme;                    // the dominant viseme (models/visemes.json)
  std::vector<std::pair<std::string, double>> weights;  // viseme -> morph weight, 0..1
};

struct GazeShift {
  double start = 0, duration = 0.3;
  std::string target;                    // "other" (the other's eyes), "up", "away-left", "away-right", "down"
  std::array<double, 3> point{0, 0, 0};  // world space, metres
  std::string node;                      // gaze-net node that chose it: "beginning-of-turn", ...
};

struct HeadMove {
  std::string lexeme = "NOD";
  double start = 0, end = 0;
  int cycles = 1;
  double angleDegrees = 8;               // per cycle, down then up
  double angularVelocity = 60;           // degrees per second
  std::string node;                      // "accent", "back-channel", ...
};

struct AgentScore {
  std::string agent;
  std::vector<Gesture> gestures;
  std::vector<FacialAction> face;
  std::vector<LipKey> lips;
  std::vector<GazeShift> gaze;
  std::vector<HeadMove> head;
};

struct Score {
  std::string scene;
  double fps = 30;
  double duration = 0;
  std::vector<AgentScore> agents;

  const AgentScore& agent(const std::string& name) const;
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(HandPose, height, distance, lateral, fingers, palm, handshape)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(StrokeKey, at, left, right)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GesturePhases, start, ready, strokeStart, stroke, strokeEnd, relax, end)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(WordRef, turn, phrase, word, text)
void to_json(nlohmann::json& j, const Gesture& g);
void from_json(const nlohmann::json& j, Gesture& g);
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(FacialAction, au, group, start, attackPeak, relax, end, amount, reason)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(LipKey, time, viseme, weights)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GazeShift, start, duration, target, point, node)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(HeadMove, lexeme, start, end, cycles, angleDegrees, angularVelocity, node)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(AgentScore, agent, gestures, face, lips, gaze, head)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(Score, scene, fps, duration, agents)

void writeScore(const std::filesystem::path& path, const Score& s);
Score readScore(const std::filesystem::path& path);  // error names 'animconv behave'

}  // namespace animconv::behavior
