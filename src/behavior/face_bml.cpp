#include "behavior/face_bml.h"

#include <algorithm>

#include <fmt/format.h>

#include "behavior/face_vocabulary.h"

namespace animconv::behavior {

namespace {

std::string at(const BmlBlock& b, double t) { return bmlTime(std::max(0.0, t - b.origin)); }

std::string syncPoints(const BmlBlock& b, double start, double peak, double relax, double end) {
  return fmt::format("start=\"{}\" attackPeak=\"{}\" relax=\"{}\" end=\"{}\"", at(b, start), at(b, peak),
                     at(b, relax), at(b, end));
}

bool inWindow(double t, double from, double to) { return t >= from && t < to; }

// BML 1.0 offsetDirection and offsetAngle for the symbolic targets around the other's eyes.
std::pair<const char*, int> gazeOffset(const std::string& target) {
  if (target == "up") return {"UP", 10};
  if (target == "away-left") return {"LEFT", 40};
  if (target == "away-right") return {"RIGHT", 40};
  if (target == "down") return {"DOWN", 35};
  return {nullptr, 0};
}

void appendFace(BmlBlock& b, const AgentScore& a, double from, double to) {
  int n = 0;
  for (size_t i = 0; i < a.face.size(); ++i) {
    const FacialAction& f = a.face[i];
    if (!inWindow(f.start, from, to)) continue;
    const std::string id = fmt::format("face-{}-{}-{:02}", a.agent, b.turn, n++);
    const std::string sync = syncPoints(b, f.start, f.attackPeak, f.relax, f.end);
    const std::string extra = fmt::format("animconv:group=\"{}\" animconv:reason=\"{}\"", f.group, xmlEscape(f.reason));
    // AU1 with its AU2 partner is the RAISE_BROWS lexeme; AU4 alone is LOWER_BROWS (a frown).
    if (f.au == kOuterBrowRaiser && f.group != "emblem") continue;
    if ((f.au == kInnerBrowRaiser || f.au == kBrowLowerer) && f.group != "emblem") {
      b.elements.push_back(fmt::format("<faceLexeme id=\"{}\" lexeme=\"{}\" amount=\"{:.2f}\" {} {}/>", id,
                                       f.au == kInnerBrowRaiser ? "RAISE_BROWS" : "LOWER_BROWS", f.amount, sync, extra));
      continue;
    }
    b.elements.push_back(fmt::format("<faceFacs id=\"{}\" au=\"{}\" amount=\"{:.2f}\" {} {}/>", id, f.au.substr(2),
                                     f.amount, sync, extra));
  }
}

void appendGaze(BmlBlock& b, const AgentScore& a, const std::string& other, double from, double to) {
  for (size_t i = 0; i < a.gaze.size(); ++i) {
    const GazeShift& g = a.gaze[i];
    if (!inWindow(g.start, from, to)) continue;
    // A gaze holds until the next shift (§4.10).
    const double end = i + 1 < a.gaze.size() ? a.gaze[i + 1].start : std::max(to, g.start + g.duration);
    std::string e = fmt::format("<gaze id=\"gaze-{}-{}-{:02}\" target=\"{}\" influence=\"HEAD\" start=\"{}\" "
                                "ready=\"{}\" relax=\"{}\" end=\"{}\"",
                                a.agent, b.turn, i, xmlEscape(g.at.empty() ? other : g.at), at(b, g.start), at(b, g.start + g.duration),
                                at(b, end), at(b, end));
    if (auto [dir, angle] = gazeOffset(g.target); dir) e += fmt::format(" offsetDirection=\"{}\" offsetAngle=\"{}\"", dir, angle);
    e += fmt::format(" animconv:target=\"{}\" animconv:point=\"{:.3f} {:.3f} {:.3f}\" animconv:node=\"{}\"/>",
                     g.target, g.point[0], g.point[1], g.point[2], g.node);
    b.elements.push_back(std::move(e));
  }
}

void appendHead(BmlBlock& b, const AgentScore& a, double from, double to) {
  for (size_t i = 0; i < a.head.size(); ++i) {
    const HeadMove& h = a.head[i];
    if (!inWindow(h.start, from, to)) continue;
    const double cycle = (h.end - h.start) / std::max(1, h.cycles);
    b.elements.push_back(fmt::format(
        "<head id=\"head-{}-{}-{:02}\" lexeme=\"{}\" repetition=\"{}\" amount=\"{:.2f}\" {} "
        "animconv:angle=\"{:.1f}\" animconv:angularVelocity=\"{:.1f}\" animconv:node=\"{}\"/>",
        a.agent, b.turn, i, h.lexeme, h.cycles, std::min(1.0, h.angleDegrees / 20),
        syncPoints(b, h.start, h.start + 0.5 * cycle, h.end - 0.5 * cycle, h.end), h.angleDegrees,
        h.angularVelocity, h.node));
  }
}

// The span of the conversation a turn's block covers.
std::pair<double, double> turnSpan(const speech::Timeline& t, const speech::Turn& turn) {
  double from = turn.start, to = t.duration + 1;
  for (size_t i = 0; i < t.turns.size(); ++i)
    if (&t.turns[i] == &turn) {
      if (i == 0) from = 0;
      if (i + 1 < t.turns.size()) to = t.turns[i + 1].start;
    }
  return {from, to};
}

const AgentScore* findAgent(const Score& score, const std::string& name) {
  for (const auto& a : score.agents)
    if (a.agent == name) return &a;
  return nullptr;
}

std::string otherOf(const Score& score, const std::string& name) {
  for (const auto& a : score.agents)
    if (a.agent != name) return a.agent;
  return name;
}

}  // namespace

void appendFaceGazeHead(BmlBlock& block, const Score& score, const speech::Timeline& t, const speech::Turn& turn) {
  const auto [from, to] = turnSpan(t, turn);
  if (const AgentScore* a = findAgent(score, turn.speaker)) appendFaceGazeHead(block, *a, otherOf(score, turn.speaker), from, to);
}

std::vector<BmlBlock> listenerBlocks(const Score& score, const speech::Timeline& t, const speech::Turn& turn) {
  std::vector<BmlBlock> blocks;
  const auto [from, to] = turnSpan(t, turn);
  for (const AgentScore& a : score.agents) {
    if (a.agent == turn.speaker) continue;
    BmlBlock b;
    b.turn = turn.index;
    b.id = fmt::format("turn-{:02}-{}", turn.index, a.agent);
    b.characterId = a.agent;
    b.language = t.language;
    b.origin = turn.start;
    appendFaceGazeHead(b, a, turn.speaker, from, to);
    if (!b.elements.empty()) blocks.push_back(std::move(b));
  }
  return blocks;
}

void appendFaceGazeHead(BmlBlock& block, const AgentScore& agent, const std::string& otherAgent, double from,
                        double to) {
  appendFace(block, agent, from, to);
  appendGaze(block, agent, otherAgent, from, to);
  appendHead(block, agent, from, to);
}

}  // namespace animconv::behavior
