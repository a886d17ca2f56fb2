#include "figure/face_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace animconv::figure {
namespace {

constexpr float kExponent = 2.3f;  // head sections are slightly square superellipses

// The head's profile: height fraction, half-width and half-depth as fractions of the head's,
// and the section's forward shift (fractions of the half-depth). Chin at the front below,
// jaw, cheekbones, the widest point above the ears, the crown.
struct ProfileStation { float v, width, depth, shift; };
constexpr std::array<ProfileStation, 12> kProfile{{
    {0.00f, 0.20f, 0.25f, 0.55f},
    {0.04f, 0.42f, 0.50f, 0.38f},
    {0.10f, 0.58f, 0.68f, 0.24f},
    {0.20f, 0.72f, 0.80f, 0.14f},
    {0.32f, 0.82f, 0.88f, 0.08f},
    {0.44f, 0.90f, 0.94f, 0.04f},
    {0.56f, 0.96f, 0.98f, 0.00f},
    {0.68f, 1.00f, 1.00f, -0.02f},
    {0.80f, 0.98f, 0.96f, -0.03f},
    {0.90f, 0.86f, 0.84f, -0.04f},
    {0.96f, 0.62f, 0.60f, -0.04f},
    {1.00f, 0.10f, 0.10f, -0.04f},
}};

ProfileStation profileAt(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  size_t i = 0;
  while (i + 2 < kProfile.size() && kProfile[i + 1].v < v) ++i;
  const auto& a = kProfile[i];
  const auto& b = kProfile[i + 1];
  const auto& a0 = kProfile[i == 0 ? 0 : i - 1];
  const auto& b1 = kProfile[std::min(i + 2, kProfile.size() - 1)];
  const float t = (v - a.v) / (b.v - a.v);
  // Catmull-Rom through the stations: a smooth profile without creases.
  auto cr = [t](float p0, float p1, float p2, float p3) {
    return 0.5f * ((2 * p1) + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t * t +
                   (-p0 + 3 * p1 - 3 * p2 + p3) * t * t * t);
  };
  return {v, cr(a0.width, a.width, b.width, b1.width), cr(a0.depth, a.depth, b.depth, b1.depth),
          cr(a0.shift, a.shift, b.shift, b1.shift)};
}

float signedPower(float c, float p) { return std::copysign(std::pow(std::fabs(c), p), c); }
float gauss(float d, float sigma) { return std::exp(-(d * d) / (sigma * sigma)); }

}  // namespace

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

FaceFrame::FaceFrame(const BodyLandmarks& b) : body(&b) {
  mm = 0.001f * b.height / 1.75f;
  eye[0] = {b.eyeX, b.eyeY, b.eyeZ};
  eye[1] = {-b.eyeX, b.eyeY, b.eyeZ};
  eyeRadius = b.eyeRadius;
  jaw = {0.0f, b.chinY + 0.40f * b.headHeight, b.headCentreZ + 0.05f * b.headHalfDepth};
  mouthY = b.mouthY;
  mouthHalfWidth = b.mouthHalfWidth;
}

glm::vec3 FaceFrame::baseSurface(float v, float theta) const {
  const BodyLandmarks& b = *body;
  const ProfileStation p = profileAt(v);
  const float q = 2.0f / kExponent;
  return {b.headHalfWidth * p.width * signedPower(std::sin(theta), q), b.chinY + v * b.headHeight,
          b.headCentreZ + b.headHalfDepth * (p.shift + p.depth * signedPower(std::cos(theta), q))};
}

float FaceFrame::baseFrontZ(float x, float y) const {
  const BodyLandmarks& b = *body;
  const ProfileStation p = profileAt((y - b.chinY) / b.headHeight);
  const float u = std::min(std::fabs(x) / (b.headHalfWidth * p.width), 1.0f);
  const float c = std::pow(std::max(0.0f, 1.0f - std::pow(u, kExponent)), 1.0f / kExponent);
  return b.headCentreZ + b.headHalfDepth * (p.shift + p.depth * c);
}

float FaceFrame::featuredZ(float x, float y, float z) const {
  const BodyLandmarks& b = *body;
  const float r = eyeRadius;
  const float front = smoothstep(0.25f, 0.7f, (z - b.headCentreZ) / b.headHalfDepth);
  if (front <= 0.0f) return z;
  const float ax = std::fabs(x);
  float dz = 0.0f;
  // Brow ridge over each eye.
  dz += 0.30f * r * gauss(y - (b.eyeY + 1.75f * r), 0.9f * r) * gauss(ax - b.eyeX, 2.4f * r);
  // Nose: a ridge from the bridge to the tip, its wings at the base.
  const float bridgeY = b.eyeY + 0.2f * r, tipY = b.chinY + 0.37f * b.headHeight, baseY = b.chinY + 0.325f * b.headHeight;
  float proj = 0.0f, width = 0.0f;
  if (y <= bridgeY && y >= tipY) {
    const float t = (bridgeY - y) / (bridgeY - tipY);
    proj = 2.0f * mm + 16.0f * mm * std::pow(t, 1.5f);
    width = 5.0f * mm + 3.5f * mm * t * t;
  } else if (y < tipY && y >= baseY) {
    const float t = (tipY - y) / (tipY - baseY);
    proj = 18.0f * mm * (1.0f - t * t);
    width = 8.5f * mm + 2.5f * mm * t;
  } else if (y > bridgeY) {
    proj = 2.0f * mm * gauss(y - bridgeY, 4.0f * mm);
    width = 5.0f * mm;
  }
  if (proj > 0.0f) dz += proj * gauss(x, width);
  // Chin.
  dz += 3.0f * mm * gauss(y - (b.chinY + 0.07f * b.headHeight), 12.0f * mm) * gauss(x, 13.0f * mm);
  // The mouth recess behind the lips.
  const float e = std::hypot(x / (1.05f * mouthHalfWidth), (y - mouthY) / (5.5f * mm));
  dz -= 6.0f * mm * (1.0f - smoothstep(0.5f, 1.0f, e));
  float out = z + front * dz;
  // Eye sockets: the skin sits behind the front of each eyeball.
  for (const glm::vec3& c : eye) {
    const float q = std::hypot((x - c.x) / (1.45f * r), (y - c.y) / (1.1f * r));
    const float w = (1.0f - smoothstep(0.6f, 1.2f, q)) * front;
    if (w > 0.0f) out = out + w * (std::min(out, c.z + 0.45f * r) - out);
  }
  return out;
}

glm::vec3 FaceFrame::browPoint(int side, float s) const {
  const float r = eyeRadius;
  const float x = float(side) * (body->eyeX - 1.25f * r + 2.9f * r * s);
  const float y = body->eyeY + 1.75f * r + 0.45f * r * std::sin(3.14159265f * (0.15f + 0.75f * s)) - 0.2f * r * s;
  return {x, y, skinFrontZ(x, y) + 0.5f * mm};
}

}  // namespace animconv::figure
