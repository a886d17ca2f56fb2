#pragma once
// Where the parts of the face are, shared by the head's shapes (head.cpp) and its morph
// targets (face_targets.cpp). All lengths scale with stature through `mm`.
#include <glm/vec3.hpp>

#include "figure/anthropometry.h"

namespace animconv::figure {

struct FaceFrame {
  const BodyLandmarks* body = nullptr;
  float mm = 0.001f;       // a millimetre of a 1.75 m figure, scaled to this one
  glm::vec3 eye[2];        // left (+x), right
  float eyeRadius = 0.0f;
  glm::vec3 jaw{0.0f};     // the temporomandibular joint
  float mouthY = 0.0f, mouthHalfWidth = 0.0f;

  explicit FaceFrame(const BodyLandmarks& b);

  // The head's surface without features, as a function of height fraction v (0 chin,
  // 1 crown) and angle theta round the vertical axis (0 = straight ahead, +x = pi/2).
  glm::vec3 baseSurface(float v, float theta) const;
  // The same surface's front (largest z) at a point of the face plane.
  float baseFrontZ(float x, float y) const;
  // The featured skin: eye sockets, brow ridge, nose, mouth recess, chin, as a new z.
  float featuredZ(float x, float y, float z) const;
  float skinFrontZ(float x, float y) const { return featuredZ(x, y, baseFrontZ(x, y)); }

  // Brows: s = 0 at the inner end, 1 at the outer; side +1 left, -1 right.
  glm::vec3 browPoint(int side, float s) const;
  // Mouth interior: the front of the recess at the mouth's centre line.
  float mouthFrontZ(float x) const { return baseFrontZ(x, mouthY); }
};

float smoothstep(float edge0, float edge1, float x);

}  // namespace animconv::figure
