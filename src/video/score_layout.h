#pragma once
// What score.png shows, before it is drawn: the score laid out on one time axis in the
// manner of the paper's Figure 4, a band per agent with one row per channel:
//   speech   the agent's words, their pitch accents above them, boundary tones at phrase ends
//   gesture  each gesture's phases: preparation, hold, stroke, hold, retraction (§4.4)
//   face     facial actions as FACS action units, by function (§4.6)
//   gaze     where the eyes are, from each shift to the next (§4.7-4.8)
//   head     nods and other head moves (§4.8)
// and, when the clip is directed, a last band "camera" with one row of its shots (shots.json).
// Marks that overlap in time go to separate lanes of their row.
#include <string>
#include <vector>

#include "behavior/score.h"
#include "direction/shots.h"
#include "speech/timeline.h"
#include "video/score_canvas.h"  // Rgb

namespace animconv::video {

struct ScoreMark {
  double start = 0, end = 0;     // seconds; start == end for a point (a boundary tone)
  std::string label;
  Rgb color{0.5f, 0.5f, 0.5f};
  int lane = 0;
  bool outline = false;          // drawn hollow: a gesture that was aborted
};

struct ScoreRow {
  std::string title;             // "speech", "gesture", "face", "gaze", "head"
  std::vector<ScoreMark> marks;
  int lanes = 1;
};

struct AgentBand {
  std::string agent;
  std::vector<ScoreRow> rows;
};

struct ScoreLayout {
  std::string scene;
  double duration = 0;
  std::vector<AgentBand> bands;
};

// One band per agent of the score, in the score's order, then the camera's when `shots` is given.
ScoreLayout layoutScore(const behavior::Score& score, const speech::Timeline& timeline,
                        const direction::ShotList* shots = nullptr);

// Rows of a band, each a named rule of what a channel shows.
ScoreRow speechRow(const std::string& agent, const speech::Timeline& timeline);
ScoreRow gestureRow(const behavior::AgentScore& agent);
ScoreRow faceRow(const behavior::AgentScore& agent);
ScoreRow gazeRow(const behavior::AgentScore& agent, double duration);
ScoreRow headRow(const behavior::AgentScore& agent);
// Each shot from its first frame to the end of its last, labelled with its kind and subject.
ScoreRow cameraRow(const direction::ShotList& shots);

// Puts each mark in the first lane where it overlaps no earlier mark; returns the lanes used.
int assignLanes(std::vector<ScoreMark>& marks);

}  // namespace animconv::video
