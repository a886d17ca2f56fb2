#include "video/score_layout.h"

#include <fmt/core.h>

#include <algorithm>

namespace animconv::video {
namespace {

// Colours of the channels; the stroke, the gesture's meaningful part, is the strongest.
constexpr Rgb kWord{0.80f, 0.86f, 0.95f};
constexpr Rgb kAccent{0.85f, 0.20f, 0.15f};
constexpr Rgb kBoundary{0.45f, 0.20f, 0.60f};
constexpr Rgb kPreparation{0.62f, 0.78f, 0.92f};
constexpr Rgb kHold{0.80f, 0.86f, 0.90f};
constexpr Rgb kStroke{0.12f, 0.35f, 0.70f};
constexpr Rgb kRetraction{0.75f, 0.75f, 0.75f};
constexpr Rgb kAborted{0.55f, 0.55f, 0.55f};
constexpr Rgb kGazeAtOther{0.20f, 0.60f, 0.30f};
constexpr Rgb kGazeAway{0.82f, 0.90f, 0.80f};
constexpr Rgb kNod{0.90f, 0.60f, 0.15f};

Rgb shotColor(const std::string& kind) {
  if (kind == "establishing" || kind == "fixed") return {0.70f, 0.70f, 0.62f};
  if (kind == "over-the-shoulder") return {0.55f, 0.72f, 0.88f};
  if (kind == "closer") return {0.30f, 0.50f, 0.80f};
  return {0.92f, 0.70f, 0.40f};  // reaction
}

Rgb faceColor(const std::string& group) {
  if (group == "conversational-signal") return {0.95f, 0.55f, 0.55f};
  if (group == "punctuator") return {0.60f, 0.80f, 0.95f};
  if (group == "manipulator") return {0.80f, 0.80f, 0.80f};
  if (group == "emblem") return {0.95f, 0.85f, 0.45f};
  return {0.85f, 0.75f, 0.90f};
}

void addSpan(std::vector<ScoreMark>& marks, double a, double b, std::string label, Rgb color, int lane) {
  if (b > a) marks.push_back({a, b, std::move(label), color, lane, false});
}

}  // namespace

int assignLanes(std::vector<ScoreMark>& marks) {
  std::vector<double> laneEnd;
  for (auto& m : marks) {
    size_t lane = 0;
    while (lane < laneEnd.size() && laneEnd[lane] > m.start) ++lane;
    if (lane == laneEnd.size()) laneEnd.push_back(m.end);
    laneEnd[lane] = m.end;
    m.lane = static_cast<int>(lane);
  }
  return std::max<int>(1, static_cast<int>(laneEnd.size()));
}

// Lane 0: pitch accents and boundary tones; lanes 1 and 2: the words, alternately, so that
// each has room for its label (Figure 4's transcript line).
ScoreRow speechRow(const std::string& agent, const speech::Timeline& timeline) {
  ScoreRow row{"speech", {}, 3};
  int wordCount = 0;
  for (const auto& turn : timeline.turns) {
    if (turn.speaker != agent) continue;
    for (const auto& phrase : turn.phrases) {
      for (const auto& word : phrase.words) {
        row.marks.push_back({word.start, word.end, word.text, kWord, 1 + wordCount++ % 2, false});
        if (word.accent) {
          const double at = word.accentPeak.value_or((word.start + word.end) / 2);
          row.marks.push_back({at, at, *word.accent, kAccent, 0, false});
        }
      }
      if (!phrase.boundary.empty()) row.marks.push_back({phrase.end, phrase.end, phrase.boundary, kBoundary, 0, false});
    }
  }
  return row;
}

// A gesture's phases as the gest-net and beat-net time them (§4.4); the label names its type
// and concept, and an aborted gesture is drawn hollow over the time it would have taken.
ScoreRow gestureRow(const behavior::AgentScore& agent) {
  ScoreRow row{"gesture", {}, 1};
  std::vector<behavior::Gesture> gestures = agent.gestures;
  std::stable_sort(gestures.begin(), gestures.end(),
                   [](const auto& a, const auto& b) { return a.phases.start < b.phases.start; });
  std::vector<ScoreMark> whole;
  for (const auto& g : gestures)
    whole.push_back({g.phases.start, std::max(g.phases.end, g.phases.start), "", kAborted, 0, g.aborted});
  row.lanes = assignLanes(whole);
  for (size_t i = 0; i < gestures.size(); ++i) {
    const auto& g = gestures[i];
    const auto& p = g.phases;
    const int lane = whole[i].lane;
    const std::string name = g.type + (g.conceptName.empty() ? "" : ": " + g.conceptName) +
                             (g.aborted ? " (aborted)" : g.foreshortened ? " (short)" : "");
    if (g.aborted) {
      row.marks.push_back({p.start, std::max(p.end, p.start), name, kAborted, lane, true});
      continue;
    }
    // The name goes on the first phase drawn: a label runs on until the lane's next label.
    const size_t first = row.marks.size();
    addSpan(row.marks, p.start, p.ready, "", kPreparation, lane);
    addSpan(row.marks, p.ready, p.strokeStart, "", kHold, lane);
    addSpan(row.marks, p.strokeStart, p.strokeEnd, "", kStroke, lane);
    addSpan(row.marks, p.strokeEnd, p.relax, "", kHold, lane);
    addSpan(row.marks, p.relax, p.end, "", kRetraction, lane);
    if (row.marks.size() > first) row.marks[first].label = name;
  }
  return row;
}

ScoreRow faceRow(const behavior::AgentScore& agent) {
  ScoreRow row{"face", {}, 1};
  for (const auto& f : agent.face) addSpan(row.marks, f.start, f.end, f.au, faceColor(f.group), 0);
  std::sort(row.marks.begin(), row.marks.end(), [](const auto& a, const auto& b) { return a.start < b.start; });
  row.lanes = assignLanes(row.marks);
  return row;
}

// Gaze holds from one shift to the next: toward the other agent (in a group, the one named) or
// away (§4.7).
ScoreRow gazeRow(const behavior::AgentScore& agent, double duration) {
  ScoreRow row{"gaze", {}, 1};
  std::vector<behavior::GazeShift> shifts = agent.gaze;
  std::stable_sort(shifts.begin(), shifts.end(), [](const auto& a, const auto& b) { return a.start < b.start; });
  for (size_t i = 0; i < shifts.size(); ++i) {
    const double until = i + 1 < shifts.size() ? shifts[i + 1].start : std::max(duration, shifts[i].start);
    const bool atOther = shifts[i].target == "other";
    // In a group the mark names the agent looked at.
    const std::string label = atOther && !shifts[i].at.empty() ? shifts[i].at : shifts[i].target;
    addSpan(row.marks, shifts[i].start, until, label, atOther ? kGazeAtOther : kGazeAway, 0);
  }
  return row;
}

ScoreRow headRow(const behavior::AgentScore& agent) {
  ScoreRow row{"head", {}, 1};
  for (const auto& h : agent.head)
    addSpan(row.marks, h.start, h.end, h.cycles > 1 ? fmt::format("{} x{}", h.lexeme, h.cycles) : h.lexeme, kNod, 0);
  std::sort(row.marks.begin(), row.marks.end(), [](const auto& a, const auto& b) { return a.start < b.start; });
  row.lanes = assignLanes(row.marks);
  return row;
}

ScoreRow cameraRow(const direction::ShotList& shots) {
  ScoreRow row{"shots", {}, 1};
  for (const auto& shot : shots.shots) {
    const std::string kind = shot.kind == "over-the-shoulder" ? "OTS" : shot.kind == "establishing" ? "wide" : shot.kind;
    addSpan(row.marks, static_cast<double>(shot.first) / shots.fps, static_cast<double>(shot.last + 1) / shots.fps,
            shot.subject.empty() ? kind : kind + " " + shot.subject, shotColor(shot.kind), 0);
  }
  return row;
}

ScoreLayout layoutScore(const behavior::Score& score, const speech::Timeline& timeline,
                        const direction::ShotList* shots) {
  ScoreLayout layout{timeline.scene.empty() ? score.scene : timeline.scene,
                     std::max(score.duration, timeline.duration), {}};
  for (const auto& a : score.agents)
    layout.bands.push_back({a.agent,
                            {speechRow(a.agent, timeline), gestureRow(a), faceRow(a),
                             gazeRow(a, layout.duration), headRow(a)}});
  if (shots) layout.bands.push_back({"camera", {cameraRow(*shots)}});
  return layout;
}

}  // namespace animconv::video
