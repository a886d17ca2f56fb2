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

#include "core/json_document.h"
#include "core/json_fields.h"
#include "scene/scene.h"

namespace animconv::behavior {

// Gesture-space vocabulary (from the gesturer's point of view).
inline const std::vector<std::string> kHeights = {"head", "shoulder", "chest", "abdomen", "belt", "lap"};
inline const std::vector<std::string> kDistances = {"touching", "close", "slightly-forward", "forward", "far"};
inline const std::vector<std::string> kLaterals = {"far-left", "left", "center", "right", "far-right"};
// Wrist directions: one or two of these joined by '-' ("forward-up").
inline const std::vector<std::string> kDirections = {"forward", "back", "up", "down", "left", "right", "in", "out"};
// The other words of the contract.
inline const std::vector<std::string> kGestureTypes = {"iconic", "metaphoric", "deictic", "beat"};
inline const std::vector<std::string> kHands = {"left", "right", "both"};
inline const std::vector<std::string> kFaceGroups = {"conversational-signal", "punctuator", "manipulator", "emblem"};
inline const std::vector<std::string> kHeadLexemes = {"NOD", "SHAKE", "TILT"};

// The names of models/handshapes.json's shapes, which animate reads (motion/handshapes.h).
using HandshapeNames = std::vector<std::string>;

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

// How a gesture is performed: its hands, words, stroke and phases as timed (§4.2). The
// timing plans it (behavior::PlannedGesture embeds it) and the score records it unchanged.
struct GesturePerformance {
  std::string hands;                     // "left", "right", "both"
  std::vector<WordRef> words;
  std::vector<StrokeKey> trajectory;
  GesturePhases phases;
  bool coarticulated = false;            // goes straight into the next gesture, no relaxation
  bool foreshortened = false;
  bool aborted = false;                  // not performed (too little time)
  std::string reason;                    // why it was co-articulated, foreshortened or aborted
};

struct Gesture : GesturePerformance {
  std::string id;                        // "g-03"
  std::string type;                      // "iconic", "metaphoric", "deictic", "beat"
  std::string conceptName;               // JSON "concept": "check"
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
  // For "other" and "up" in a group: the agent looked at. Left out (empty) with two agents,
  // where the other agent is the only one.
  std::string at;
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

constexpr auto jsonFields(const HandPose*) {
  return std::tuple{jsonField("height", &HandPose::height), jsonField("distance", &HandPose::distance),
                    jsonField("lateral", &HandPose::lateral), jsonField("fingers", &HandPose::fingers),
                    jsonField("palm", &HandPose::palm), jsonField("handshape", &HandPose::handshape)};
}
constexpr auto jsonFields(const StrokeKey*) {
  return std::tuple{jsonField("at", &StrokeKey::at), jsonField("left", &StrokeKey::left),
                    jsonField("right", &StrokeKey::right)};
}
constexpr auto jsonFields(const GesturePhases*) {
  using P = GesturePhases;
  return std::tuple{jsonField("start", &P::start), jsonField("ready", &P::ready),
                    jsonField("strokeStart", &P::strokeStart), jsonField("stroke", &P::stroke),
                    jsonField("strokeEnd", &P::strokeEnd), jsonField("relax", &P::relax), jsonField("end", &P::end)};
}
constexpr auto jsonFields(const WordRef*) {
  return std::tuple{jsonField("turn", &WordRef::turn), jsonField("phrase", &WordRef::phrase),
                    jsonField("word", &WordRef::word), jsonField("text", &WordRef::text)};
}
constexpr auto jsonFields(const GesturePerformance*) {
  using P = GesturePerformance;
  return std::tuple{jsonField("hands", &P::hands), jsonField("words", &P::words),
                    jsonField("trajectory", &P::trajectory), jsonField("phases", &P::phases),
                    jsonField("coarticulated", &P::coarticulated), jsonField("foreshortened", &P::foreshortened),
                    jsonField("aborted", &P::aborted), jsonField("reason", &P::reason)};
}
constexpr auto jsonFields(const Gesture*) {
  return std::tuple{jsonBase<GesturePerformance>(), jsonField("id", &Gesture::id), jsonField("type", &Gesture::type),
                    jsonField("concept", &Gesture::conceptName), jsonField("superimposedOn", &Gesture::superimposedOn)};
}
constexpr auto jsonFields(const FacialAction*) {
  using F = FacialAction;
  return std::tuple{jsonField("au", &F::au), jsonField("group", &F::group), jsonField("start", &F::start),
                    jsonField("attackPeak", &F::attackPeak), jsonField("relax", &F::relax),
                    jsonField("end", &F::end), jsonField("amount", &F::amount), jsonField("reason", &F::reason)};
}
constexpr auto jsonFields(const LipKey*) {
  return std::tuple{jsonField("time", &LipKey::time), jsonField("viseme", &LipKey::viseme),
                    jsonField("weights", &LipKey::weights)};
}
constexpr auto jsonFields(const GazeShift*) {
  return std::tuple{jsonField("start", &GazeShift::start), jsonField("duration", &GazeShift::duration),
                    jsonField("target", &GazeShift::target), jsonField("point", &GazeShift::point),
                    jsonField("node", &GazeShift::node), jsonField("at", &GazeShift::at, JsonRule::OmitEmpty)};
}
constexpr auto jsonFields(const HeadMove*) {
  using H = HeadMove;
  return std::tuple{jsonField("lexeme", &H::lexeme), jsonField("start", &H::start), jsonField("end", &H::end),
                    jsonField("cycles", &H::cycles), jsonField("angleDegrees", &H::angleDegrees),
                    jsonField("angularVelocity", &H::angularVelocity), jsonField("node", &H::node)};
}
constexpr auto jsonFields(const AgentScore*) {
  using A = AgentScore;
  return std::tuple{jsonField("agent", &A::agent), jsonField("gestures", &A::gestures), jsonField("face", &A::face),
                    jsonField("lips", &A::lips), jsonField("gaze", &A::gaze), jsonField("head", &A::head)};
}
constexpr auto jsonFields(const Score*) {
  return std::tuple{jsonField("scene", &Score::scene), jsonField("fps", &Score::fps),
                    jsonField("duration", &Score::duration), jsonField("agents", &Score::agents)};
}

void writeScore(const std::filesystem::path& path, const Score& s);
// Reads score.json strictly (core/json_strict.h): besides the fields and their types, the
// vocabularies above, the face's action units and the visemes, gesture phases in their order,
// amounts and weights from 0 to 1, lip keys in time order, a superimposed beat on a gesture of
// its agent, one score per agent, the agents those of `scene` and the handshapes those of
// `handshapes` (when given). A missing file names 'animconv behave'.
Score readScore(const std::filesystem::path& path, const scene::Scene* scene = nullptr,
                const std::vector<std::string>* handshapes = nullptr);
Score parseScore(const JsonNode& root, const scene::Scene* scene = nullptr,
                 const std::vector<std::string>* handshapes = nullptr);

}  // namespace animconv::behavior
