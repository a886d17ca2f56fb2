#include "synthetic_score.h"

namespace animconv::motion::test {

behavior::Score bankScore(double duration) {
  behavior::Score s;
  s.scene = "bank";
  s.fps = 30;
  s.duration = duration;
  behavior::AgentScore gilbert, george;
  gilbert.agent = "Gilbert";
  george.agent = "George";
  behavior::Gesture g;
  g.id = "g-01", g.type = "iconic", g.conceptName = "check", g.hands = "both";
  g.phases = {0.1, 0.5, 0.6, 0.8, 1.0, 1.2, 1.7};
  behavior::HandPose left;
  left.height = "chest", left.distance = "forward", left.lateral = "left", left.handshape = "sketch";
  left.fingers = "forward", left.palm = "down";
  behavior::StrokeKey k0, k1;
  k0.at = 0, k0.left = left;
  k1.at = 1, k1.left = left;
  k1.left->lateral = "far-left";
  g.trajectory = {k0, k1};
  gilbert.gestures = {g};
  behavior::FacialAction brow;
  brow.au = "AU1", brow.start = 0.6, brow.attackPeak = 0.7, brow.relax = 0.9, brow.end = 1.0, brow.amount = 0.8;
  brow.group = "conversational-signal";
  gilbert.face = {brow};
  for (int i = 0; i < 20; ++i) {
    behavior::LipKey k;
    k.time = 0.3 + i / 30.0, k.viseme = i % 2 ? "C" : "B";
    k.weights = {{k.viseme, 0.8}, {"X", 0.2}};
    gilbert.lips.push_back(k);
  }
  behavior::GazeShift away;
  away.start = 0.2, away.duration = 0.3, away.target = "away-left", away.point = {-0.6, 1.8, 1.5};
  gilbert.gaze = {away};
  behavior::HeadMove nod;
  nod.start = 1.0, nod.end = 1.6, nod.cycles = 2, nod.angleDegrees = 6, nod.angularVelocity = 50;
  nod.node = "back-channel";
  george.head = {nod};
  behavior::FacialAction blink;
  blink.au = "AU45", blink.start = 0.4, blink.attackPeak = 0.45, blink.relax = 0.5, blink.end = 0.6;
  blink.group = "manipulator";
  george.face = {blink};
  s.agents = {gilbert, george};
  return s;
}

}  // namespace animconv::motion::test
