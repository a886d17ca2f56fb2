#include "direction/framing.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "direction/line_of_interest.h"

namespace animconv::direction {

namespace {

glm::vec3 vec(const scene::Vec3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

glm::vec3 flat(glm::vec3 v) {
  v.y = 0;
  const float l = glm::length(v);
  return l > 1e-5f ? v / l : glm::vec3(1, 0, 0);
}

// The film basis of a camera looking along `forward` (as render::CameraRig::lookAt makes it).
void basis(glm::vec3 forward, glm::vec3& right, glm::vec3& up) {
  glm::vec3 worldUp(0, 1, 0);
  if (std::abs(glm::dot(forward, worldUp)) > 0.999f) worldUp = {0, 0, -1};
  right = glm::normalize(glm::cross(forward, worldUp));
  up = glm::cross(right, forward);
}

// Room above the head, in metres.
constexpr float kHeadroom = 0.08f;

enum Parts { kHead = 1, kHands = 2, kChest = 4, kWaist = 8, kGesturingHands = 16 };

// The corners of an agent's head and hand boxes, and its chest and waist joints, at every frame.
void addPoints(std::vector<glm::vec3>& points, const FigureTrack& track, const Gesturing& gesturing, size_t agent,
               const std::vector<FrameSpan>& spans, int parts) {
  for (const FrameSpan& span : spans)
    for (int64_t f = span.first; f <= span.last; ++f) {
      const FigureFrame& ff = track.at(agent, f);
      if (parts & kHead) {
        for (const auto& c : ff.head.corners()) points.push_back(c);
        points.push_back(glm::vec3(ff.head.centre().x, ff.head.hi.y + kHeadroom, ff.head.centre().z));
      }
      if ((parts & kHands) || ((parts & kGesturingHands) && gesturing[agent][static_cast<size_t>(f)]))
        for (const Bounds* b : {&ff.leftHand, &ff.rightHand})
          for (const auto& c : b->corners()) points.push_back(c);
      if (parts & kChest) points.push_back(ff.chest);
      if (parts & kWaist) points.push_back(ff.pelvis);
    }
}

// Steps the eye back along its view until it is outside every figure over the shot's frames
// (a wide gesture may sweep a hand where a close camera stands).
glm::vec3 outsideFigures(glm::vec3 eye, glm::vec3 target, const FigureTrack& track, const std::vector<FrameSpan>& spans) {
  const glm::vec3 back = glm::normalize(eye - target);
  for (int step = 0; step < 40; ++step) {
    bool inside = false;
    for (size_t a = 0; a < track.agents.size() && !inside; ++a)
      for (const FrameSpan& span : spans)
        for (int64_t f = span.first; f <= span.last && !inside; ++f) {
          Bounds b = track.at(a, f).body;
          b.lo -= glm::vec3(0.08f), b.hi += glm::vec3(0.08f);
          inside = b.contains(eye);
        }
    if (!inside) return eye;
    eye += back * 0.05f;
  }
  return eye;
}

glm::vec3 headAt(const FigureTrack& track, size_t agent, int64_t frame) { return track.at(agent, frame).head.centre(); }

}  // namespace

CameraPose aimAt(glm::vec3 eye, const std::vector<glm::vec3>& points, float aspect, float margin, float minFov,
                 float maxFov) {
  glm::vec3 centre(0.0f);
  for (const auto& p : points) centre += p;
  centre /= static_cast<float>(std::max<size_t>(points.size(), 1));
  glm::vec3 forward = glm::normalize(centre - eye);
  float halfX = 0, halfY = 0;
  // Re-aim at the middle of the points' extent on the film until it settles.
  for (int iteration = 0; iteration < 6; ++iteration) {
    glm::vec3 right, up;
    basis(forward, right, up);
    float lx = 1e9f, hx = -1e9f, ly = 1e9f, hy = -1e9f;
    for (const auto& p : points) {
      const glm::vec3 d = p - eye;
      const float z = std::max(glm::dot(d, forward), 0.05f);
      const float x = glm::dot(d, right) / z, y = glm::dot(d, up) / z;
      lx = std::min(lx, x), hx = std::max(hx, x), ly = std::min(ly, y), hy = std::max(hy, y);
    }
    halfX = 0.5f * (hx - lx), halfY = 0.5f * (hy - ly);
    forward = glm::normalize(forward + 0.5f * (lx + hx) * right + 0.5f * (ly + hy) * up);
  }
  const float tanHalf = std::max(halfY, halfX / aspect) * (1.0f + margin);
  CameraPose pose;
  pose.position = eye;
  pose.target = eye + forward * std::max(glm::length(centre - eye), 0.1f);
  pose.fovDegrees = std::clamp(glm::degrees(2.0f * std::atan(tanHalf)), minFov, maxFov);
  return pose;
}

// The distance along `dir` from `from` at which the points fill about `fovDegrees`: the fit
// scales with the inverse of the distance.
float distanceFor(glm::vec3 from, glm::vec3 dir, float start, const std::vector<glm::vec3>& points, float aspect,
                  float margin, float fovDegrees) {
  float distance = start;
  for (int i = 0; i < 4; ++i) {
    const CameraPose p = aimAt(from + dir * distance, points, aspect, margin, 0.5f, 150.0f);
    distance *= std::tan(glm::radians(p.fovDegrees) * 0.5f) / std::tan(glm::radians(fovDegrees) * 0.5f);
    distance = std::clamp(distance, 0.8f, 6.0f);
  }
  return distance;
}

CameraPose frameShot(const PlannedShot& shot, const std::vector<FrameSpan>& spans, const scene::Scene& scene,
                     const FigureTrack& track, const Gesturing& gesturing, float aspect) {
  const int64_t first = spans.front().first;
  std::vector<glm::vec3> points;
  glm::vec3 eye(0.0f);
  float margin = 0.1f, minFov = 8.0f, maxFov = 60.0f;
  if (shot.kind == "establishing" || shot.subject.empty()) {
    // The line of interest of a group: its two agents farthest apart.
    const auto [a, b] = widestPair(scene);
    glm::vec3 centre(0.0f);
    for (const auto& agent : scene.agents) {
      const size_t t = track.agentIndex(agent.name);
      addPoints(points, track, gesturing, t, spans, kHead | kHands | kWaist);
      centre += headAt(track, t, first);
    }
    centre /= static_cast<float>(scene.agents.size());
    const glm::vec3 side = cameraSide(vec(scene.agents[a].position), vec(scene.agents[b].position));
    // Far enough that the group fits a 28 degree field of view: the fit scales with 1/distance.
    const glm::vec3 from = centre + glm::vec3(0, 0.1f, 0);
    eye = from + side * distanceFor(from, side, 3.0f, points, aspect, margin, 28.0f);
  } else {
    const bool reaction = shot.kind == "reaction";
    const std::string& looker = reaction ? shot.speaker : shot.addressee;  // whose side we film from
    const size_t subject = track.agentIndex(shot.subject);
    const size_t other = track.agentIndex(looker.empty() ? scene.other(shot.subject).name : looker);
    const glm::vec3 side = cameraSide(vec(scene.agent(shot.speaker).position), vec(scene.agent(shot.addressee).position));
    const glm::vec3 s = headAt(track, subject, first), o = headAt(track, other, first);
    const glm::vec3 away = flat(o - s);  // from the subject toward the one it talks with
    if (shot.kind == "over-the-shoulder") {
      eye = o + away * 0.9f + side * 0.55f + glm::vec3(0, 0.05f, 0);
      addPoints(points, track, gesturing, subject, spans, kHead | kChest | kWaist | kGesturingHands);
      minFov = 14.0f;
    } else {
      // Closer and reaction: 40 degrees off the line, toward the cameras' side.
      const float angle = glm::radians(40.0f);
      const glm::vec3 dir = away * std::cos(angle) + side * std::sin(angle);
      addPoints(points, track, gesturing, subject, spans, kHead | kChest | kGesturingHands);
      margin = 0.12f;
      const glm::vec3 from = s - glm::vec3(0, 0.04f, 0);
      eye = from + dir * distanceFor(from, dir, 1.5f, points, aspect, margin, reaction ? 20.0f : 24.0f);
    }
  }
  CameraPose pose = aimAt(eye, points, aspect, margin, minFov, maxFov);
  const glm::vec3 moved = outsideFigures(pose.position, pose.target, track, spans);
  if (moved != pose.position) pose = aimAt(moved, points, aspect, margin, minFov, maxFov);
  return pose;
}

CameraPose defaultTwoShot(const scene::Scene& scene, float figureTop, float aspect) {
  const auto [ia, ib] = widestPair(scene);
  const glm::vec3 a = vec(scene.agents[ia].position), b = vec(scene.agents[ib].position);
  glm::vec3 mid = 0.5f * (a + b);
  glm::vec3 axis = b - a;
  axis.y = 0;
  float width = glm::length(axis) + 0.8f;
  const glm::vec3 side = cameraSide(a, b);
  // A group: every agent across the frame, and the camera as much nearer the wall as the agent
  // standing nearest to it is in front of the group's centre.
  float inFront = 0;
  if (scene.agents.size() > 2) {
    const glm::vec3 along = flat(axis);
    glm::vec3 centre(0.0f);
    for (const auto& agent : scene.agents) centre += vec(agent.position);
    centre /= static_cast<float>(scene.agents.size());
    float lo = 0, hi = 0;
    for (const auto& agent : scene.agents) {
      const glm::vec3 d = vec(agent.position) - centre;
      lo = std::min(lo, glm::dot(d, along)), hi = std::max(hi, glm::dot(d, along));
      inFront = std::max(inFront, glm::dot(d, side));
    }
    mid = centre + along * (0.5f * (lo + hi));
    width = hi - lo + 0.8f;
  }
  // Vertical framing: from a little above the heads down to below the counter top, where
  // the hands gesture (§4.5); horizontal: every figure and its gesture space.
  const float top = figureTop + 0.12f, bottom = std::max(0.0f, figureTop - 1.15f);
  const float fov = 28.0f;
  const float tanHalf = std::tan(glm::radians(fov) * 0.5f);
  const float distance = std::max((top - bottom) * 0.5f / tanHalf, width * 0.5f / (tanHalf * aspect)) + inFront;
  const glm::vec3 target(mid.x, 0.5f * (top + bottom), mid.z);
  // Slightly above the faces, looking down a little, as a person standing would.
  CameraPose pose;
  pose.position = target + side * distance + glm::vec3(0, 0.18f, 0);
  pose.target = target;
  pose.fovDegrees = fov;
  return pose;
}

}  // namespace animconv::direction
