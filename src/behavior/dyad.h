#pragma once
// The dyad model of §4.8 (after Cappella [6]): "a person can have the floor talking or
// pausing, but loses it as soon as the other person starts talking". While one agent holds
// the floor the pair is in one of 3 activities (holder talks and the other pauses, both talk,
// both pause) x 4 gaze states (each agent gazing at the other or not): 12 states per floor
// holder, 24 per dyad. Each role has a table of the 12 state probabilities for when it holds
// the floor (models/gaze-defaults.json, replaceable per agent in the scene); a node of the
// gaze net is characterized by a set of states, and its probability is that sub-matrix's
// probability relative to the particular state it is entered in.
//
// A group (three or four agents) is read as a dyad plus bystanders, turn by turn: the speaker
// and the turn's addressee are the pair, and their nets run the dyad's nodes with the
// speaker's table exactly as with two agents; every other agent is a bystander of that turn
// and takes its probabilities from the file's "bystanders" table (BystanderTable). With two
// agents there are no bystanders and nothing changes.
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace animconv {
class JsonNode;
}

namespace animconv::behavior {

enum class Activity { Talking, BothTalking, Pausing };      // of the floor holder
enum class DyadGaze { Mutual, HolderOnly, OtherOnly, Neither };

struct FloorTable {
  // weights[activity][gaze]; any scale, normalized when used.
  std::array<std::array<double, 4>, 3> weights{};
  double floorShare = 0.5;               // how much of the conversation this role holds the floor
  double backChannelNod = 0.6;           // as listener: P(nod | back-channel after a signal)

  double weight(Activity a, DyadGaze g) const { return weights[static_cast<int>(a)][static_cast<int>(g)]; }
  // P(the holder gazes at the other | activity): the sub-matrix {Mutual, HolderOnly}.
  double holderGazes(Activity a) const;
  // P(the other gazes at the holder | activity, whether the holder gazes).
  double otherGazes(Activity a, bool holderGazes) const;
  // P(the holder gazes | activity, whether the other gazes).
  double holderGazesGiven(Activity a, bool otherGazes) const;
};

// How a bystander of a turn (neither its speaker nor its addressee) takes part, and how the
// speaker includes the bystanders (models/gaze-defaults.json "bystanders").
struct BystanderTable {
  double looksAtSpeaker = 0.8;           // at the turn's start: looks at the speaker (else the addressee)
  double backChannel = 0.4;              // after the speaker's within-turn signal: looks back at the speaker
  double backChannelNod = 0.2;           //   ... and nods (the addressee nods by its role's backChannelNod)
  double speakerGlances = 0.3;           // the speaker's look on an accent goes to a bystander instead
};

// The probability of each node of the gaze net while a holder of this table has the floor.
struct NodeProbabilities {
  double shortTurnSpeaker = 0;           // planning/short-turn: speaker looks at listener (mutual gaze)
  double shortTurnListener = 0;          //   ... and the listener looks back
  double beginningOfTurn = 0;            // planning/beginning-of-turn: speaker looks away
  double accent = 0;                     // comment/accent: speaker looks at listener and nods
  double question = 0;                   // comment/question: speaker looks at listener, up at its end
  double questionListener = 0;           //   ... and the listener looks back (mutual gaze)
  double answer = 0;                     // comment/answer: speaker looks away
  double endOfTurn = 0;                  // control/end-of-turn: speaker looks at listener
  double turnRequest = 0;                // control/turn-request: listener looks up at speaker
  double withinTurn = 0;                 // feedback/within-turn: speaker looks at listener in a pause
  double backChannel = 0;                // feedback/back-channel after a within-turn signal: listener looks
  double backChannelUnsignalled = 0;     //   ... when the speaker gave no signal (less likely, §4.7)
  double backChannelNod = 0;             //   listener nods, after a signal
  double backChannelNodUnsignalled = 0;  //   ... without one
  double continuation = 0;               // feedback/continuation: speaker looks away
};

class DyadModel {
 public:
  // The defaults file's role tables, then each agent's "gaze" table from the scene.
  static DyadModel load(const scene::Scene& scene, const std::filesystem::path& defaults);

  const FloorTable& tableOf(const std::string& agent) const;
  // The 24-state distribution: P(holder, activity, gaze) with the floor shares.
  double stateProbability(const std::string& holder, Activity a, DyadGaze g) const;
  // `addressee`: the turn's, whose table gives the back-channel nod; empty: the other agent
  // of a dyad.
  NodeProbabilities nodeProbabilities(const std::string& holder, const std::string& addressee = "") const;
  const BystanderTable& bystanders() const { return bystanders_; }

 private:
  std::map<std::string, FloorTable> agents_;
  BystanderTable bystanders_;
};

// models/gaze-defaults.json "bystanders": every probability given, each 0..1.
BystanderTable parseBystanderTable(const JsonNode& node);

// models/gaze-defaults.json: a complete table (scene/gaze_table.h) for each role.
std::map<std::string, FloorTable> parseGazeDefaults(const JsonNode& root);

}  // namespace animconv::behavior
