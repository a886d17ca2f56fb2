#include "figure/face_targets.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "behavior/face_vocabulary.h"

namespace animconv::figure {
namespace {

float gauss(float d, float sigma) { return std::exp(-(d * d) / (sigma * sigma)); }

// The jaw opens by turning about the temporomandibular joint's x axis (chin down).
glm::vec3 jawRotation(const FaceFrame& f, const glm::vec3& p, float degrees) {
  const float a = glm::radians(degrees);
  const glm::vec3 d = p - f.jaw;
  const glm::vec3 r(d.x, d.y * std::cos(a) - d.z * std::sin(a), d.y * std::sin(a) + d.z * std::cos(a));
  return f.jaw + r - p;
}

// A lip point's motion without the jaw: the centre opens, the corners spread or round.
glm::vec3 lipMotion(const FaceFrame& f, const MouthShape& m, bool upper, const glm::vec3& p) {
  const float sx = std::clamp(p.x / f.mouthHalfWidth, -1.0f, 1.0f);
  const float centre = 1.0f - sx * sx;
  glm::vec3 d(0.0f);
  d.y = (upper ? m.upperUp : -m.lowerDown) * std::pow(centre, 0.8f) + m.cornerUp * (0.25f + 0.75f * sx * sx);
  d.x = m.spread * p.x / f.mm;
  d.z = m.forward * (0.4f + 0.6f * centre) - (upper ? 0.0f : m.lowerBack * centre) - std::fabs(m.cornerUp) * 0.3f * sx * sx;
  return d * f.mm;
}

}  // namespace

MouthShape mouthShapeOf(const std::string& t) {
  //                                      up    down  spread corner fwd  back  jaw
  static const std::map<std::string, MouthShape> shapes{
      {behavior::kLipCornerPuller, {0.3f, 0.3f, 0.14f, 3.5f, -0.5f, 0.0f, 0.0f}},
      {behavior::kLipCornerDepressor, {0.0f, 0.4f, 0.02f, -3.0f, 0.0f, 0.0f, 0.0f}},
      {behavior::kLipsPart, {1.8f, 2.2f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f}},
      {behavior::kJawDrop, {0.4f, 0.8f, -0.02f, 0.0f, 0.0f, 0.0f, 10.0f}},
      {behavior::visemeTarget("A"), {-0.5f, -0.5f, 0.0f, 0.0f, 0.4f, 0.0f, 0.0f}},   // M B P: closed, pressed
      {behavior::visemeTarget("B"), {1.2f, 1.0f, 0.08f, 0.0f, 0.0f, 0.0f, 1.5f}},    // K S T EE: teeth together
      {behavior::visemeTarget("C"), {1.8f, 1.0f, 0.04f, 0.0f, 0.0f, 0.0f, 6.0f}},    // EH AE: open
      {behavior::visemeTarget("D"), {2.5f, 1.5f, -0.02f, 0.0f, 0.0f, 0.0f, 13.0f}},  // AA: wide open
      {behavior::visemeTarget("E"), {1.5f, 1.0f, -0.25f, 0.0f, 2.5f, 0.0f, 7.0f}},   // AO ER: rounded
      {behavior::visemeTarget("F"), {0.7f, 0.5f, -0.42f, 0.0f, 5.0f, 0.0f, 2.5f}},   // UW OW W: puckered
      {behavior::visemeTarget("G"), {2.0f, -1.5f, 0.0f, 0.0f, 0.0f, 3.5f, 1.5f}},    // F V: lower lip under the teeth
      {behavior::visemeTarget("H"), {2.0f, 1.2f, 0.0f, 0.0f, 0.0f, 0.0f, 7.0f}},     // L: tongue up, open
  };
  const auto it = shapes.find(t);
  return it == shapes.end() ? MouthShape{} : it->second;
}

glm::vec3 browOffset(const FaceFrame& f, const std::string& t, int side, float s) {
  glm::vec3 d(0.0f);
  if (t == behavior::kInnerBrowRaiser) d = {float(side) * 0.4f * (1.0f - s), 6.0f * std::pow(1.0f - s, 1.3f), 0.0f};
  else if (t == behavior::kOuterBrowRaiser) d = {0.0f, 5.5f * std::pow(s, 1.2f), 0.0f};
  else if (t == behavior::kBrowLowerer) d = {-float(side) * 2.2f * (1.0f - s), -3.4f * (1.0f - 0.5f * s), 0.6f};
  d.z -= 0.12f * d.y;  // the forehead curves back above the brows
  return d * f.mm;
}

glm::vec3 faceOffset(const FaceFrame& f, const std::string& t, FacePart part, const glm::vec3& p) {
  if (part == FacePart::Static) return glm::vec3(0.0f);
  const MouthShape m = mouthShapeOf(t);
  const bool below = p.y < f.mouthY;
  if (part == FacePart::UpperLip) return lipMotion(f, m, true, p);
  if (part == FacePart::LowerLip) return lipMotion(f, m, false, p) + jawRotation(f, p, m.jawDegrees);
  if (part == FacePart::MouthInside)
    return lipMotion(f, m, !below, p) + (below ? jawRotation(f, p, m.jawDegrees) : glm::vec3(0.0f));
  // Skin: follows the lips near the mouth, the jaw below it, the brows above the eyes.
  const BodyLandmarks& b = *f.body;
  const float front = smoothstep(0.2f, 0.6f, (p.z - b.headCentreZ) / b.headHalfDepth);
  glm::vec3 d(0.0f);
  const float e = std::hypot(p.x / (1.1f * f.mouthHalfWidth), (p.y - f.mouthY) / (6.0f * f.mm));
  const float nearMouth = 1.0f - smoothstep(1.0f, 2.4f, e);
  d += nearMouth * front * lipMotion(f, m, !below, p);
  if (below && m.jawDegrees != 0.0f) {
    const float ramp = smoothstep(0.5f * f.mm, 14.0f * f.mm, f.mouthY - p.y);
    const float forward = smoothstep(f.jaw.z - 0.2f * b.headHalfDepth, f.jaw.z + 0.5f * b.headHalfDepth, p.z);
    const float w = std::max(ramp, nearMouth) * forward;
    d += w * jawRotation(f, p, m.jawDegrees);
  }
  for (int side : {1, -1}) {
    const float sx = (float(side) * p.x - (b.eyeX - 1.25f * f.eyeRadius)) / (2.9f * f.eyeRadius);
    const float s = std::clamp(sx, 0.0f, 1.0f);
    const glm::vec3 brow = f.browPoint(side, s);
    const float dy = p.y - brow.y;
    const float vertical = gauss(dy, dy > 0 ? 14.0f * f.mm : 4.0f * f.mm);
    const float horizontal = gauss(sx - s, 0.35f);
    d += front * vertical * horizontal * browOffset(f, t, side, s);
  }
  return d;
}

}  // namespace animconv::figure
