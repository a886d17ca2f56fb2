#include "figure/head.h"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "figure/face_geometry.h"
#include "figure/face_targets.h"
#include "figure/primitives.h"

namespace animconv::figure {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// Fills a part's morph offsets from the face's displacement fields.
void addFaceTargets(MeshPart& part, const FaceFrame& face, FacePart kind) {
  for (const std::string& t : faceTargetNames()) {
    std::vector<glm::vec3> offsets(part.positions.size(), glm::vec3(0.0f));
    if (t != behavior::visemeTarget(behavior::kRestViseme) && t != behavior::kBlink)
      for (size_t i = 0; i < offsets.size(); ++i) offsets[i] = faceOffset(face, t, kind, part.positions[i]);
    part.targetOffsets.push_back(std::move(offsets));
  }
}

// The skin of the head: rings from the chin up to the crown, denser at the face (the angle
// is warped towards theta = 0), shaped by the face's features.
MeshPart headSkin(const FaceFrame& face) {
  constexpr int kAround = 112, kRings = 84;
  std::vector<std::vector<glm::vec3>> rings;
  for (int i = 1; i < kRings; ++i) {
    const float v = float(i) / float(kRings);
    std::vector<glm::vec3> ring;
    for (int k = 0; k < kAround; ++k) {
      const float psi = 2.0f * kPi * float(k) / float(kAround);
      const float theta = psi - 0.62f * std::sin(psi);
      glm::vec3 p = face.baseSurface(v, theta);
      p.z = face.featuredZ(p.x, p.y, p.z);
      ring.push_back(p);
    }
    rings.push_back(std::move(ring));
  }
  const glm::vec3 chin = face.baseSurface(0.0f, 0.0f);
  const glm::vec3 crown = face.baseSurface(1.0f, 0.0f);
  MeshPart skin = ringSurface(rings, {0.0f, chin.y, chin.z}, {0.0f, crown.y, crown.z}, "skin");
  return skin;
}

// Hair: the skull's surface pushed out a few millimetres above a hairline and sunk under the
// skin below it, so the hairline is a clean curve: high on the forehead, down to the temples,
// behind the ears, low at the nape.
MeshPart hairCap(const FaceFrame& face) {
  constexpr int kAround = 96, kRings = 60;
  const BodyLandmarks& b = *face.body;
  const glm::vec3 centre(0.0f, b.headCentreY, b.headCentreZ);
  auto hairline = [](float theta) {  // height fraction of the hairline round the head
    const float c = std::cos(theta), s = std::fabs(std::sin(theta));
    const float front = 0.80f - 0.05f * s * s, back = 0.30f;
    const float t = 0.5f * (1.0f - c);  // 0 ahead, 1 behind
    return front + (back - front) * smoothstep(0.25f, 0.85f, t) + 0.06f * std::exp(-std::pow((t - 0.5f) / 0.09f, 2.0f));
  };
  std::vector<std::vector<glm::vec3>> rings;
  for (int i = 1; i < kRings; ++i) {
    const float v = 0.2f + 0.8f * float(i) / float(kRings);
    std::vector<glm::vec3> ring;
    for (int k = 0; k < kAround; ++k) {
      const float theta = 2.0f * kPi * float(k) / float(kAround);
      glm::vec3 p = face.baseSurface(v, theta);
      const float cover = smoothstep(-0.015f, 0.015f, v - hairline(theta));
      const float thickness = (3.5f + 3.0f * smoothstep(0.7f, 1.0f, v)) * face.mm;
      // Below the hairline the cap shrinks well inside the skull, clear of the mouth's recess.
      const glm::vec3 out = glm::normalize(p - centre);
      const glm::vec3 hidden = centre + (p - centre) * 0.75f;
      ring.push_back(hidden + cover * (p + out * thickness - hidden));
    }
    rings.push_back(std::move(ring));
  }
  const glm::vec3 bottom = centre - glm::vec3(0.0f, 0.2f * b.headHeight, 0.0f);  // inside the skull
  const glm::vec3 top = face.baseSurface(1.0f, 0.0f) + glm::vec3(0.0f, 4.0f * face.mm, 0.0f);
  return ringSurface(rings, bottom, top, "hair");
}

// A lip: a tube from one mouth corner to the other, fullest at the middle.
MeshPart lip(const FaceFrame& face, bool upper) {
  constexpr int kSections = 28, kAround = 16;
  const float w = face.mouthHalfWidth, mm = face.mm;
  std::vector<std::vector<glm::vec3>> rings;
  for (int i = 1; i < kSections; ++i) {
    const float s = -1.0f + 2.0f * float(i) / float(kSections);
    const float full = std::pow(1.0f - s * s, 0.55f);
    const float x = w * s;
    const float y = face.mouthY + (upper ? 3.7f : -4.7f) * mm * full;
    const float z = face.mouthFrontZ(x) - 0.6f * mm;
    const float ru = (upper ? 3.9f : 4.9f) * mm * (0.3f + 0.7f * full);
    const float rv = (upper ? 3.8f : 4.2f) * mm * (0.45f + 0.55f * full);
    // The tube's section turns with the face's curve round the mouth.
    const float dzdx = (face.mouthFrontZ(x + 0.5f * mm) - face.mouthFrontZ(x - 0.5f * mm)) / mm;
    const glm::vec3 normal = glm::normalize(glm::vec3(-dzdx, 0.0f, 1.0f));
    std::vector<glm::vec3> ring;
    for (int k = 0; k < kAround; ++k) {
      const float a = 2.0f * kPi * float(k) / float(kAround);
      ring.push_back(glm::vec3(x, y, z) + kY * (ru * std::cos(a)) + normal * (rv * std::sin(a)));
    }
    rings.push_back(std::move(ring));
  }
  const glm::vec3 left(-w * 1.02f, face.mouthY, face.mouthFrontZ(w) - 1.5f * mm);
  const glm::vec3 right(w * 1.02f, face.mouthY, face.mouthFrontZ(w) - 1.5f * mm);
  MeshPart part = ringSurface(rings, left, right, "lips");
  addFaceTargets(part, face, upper ? FacePart::UpperLip : FacePart::LowerLip);
  return part;
}

// The face mesh on skullbase: skin (with ears), hair, lips, the mouth's dark inside, the
// upper teeth. Every part carries every target so the mesh's primitives agree.
Segment faceSegment(const BodyLandmarks& b, const FaceFrame& face) {
  Segment s{"skullbase", {}, true};
  MeshPart skin = headSkin(face);
  for (int side : {1, -1}) {
    const float v = (b.eyeY - 0.3f * face.eyeRadius - b.chinY) / b.headHeight;
    const glm::vec3 edge = face.baseSurface(v, float(side) * 0.5f * kPi);
    skin.append(ellipsoid(edge + glm::vec3(-float(side) * 2.0f * face.mm, -2.0f * face.mm, -0.10f * b.headHalfDepth), kY, kX,
                          17.0f * face.mm, 6.0f * face.mm, 10.0f * face.mm, 16, 6, "skin"));
  }
  addFaceTargets(skin, face, FacePart::Skin);
  s.parts.push_back(std::move(skin));

  MeshPart hair = hairCap(face);
  addFaceTargets(hair, face, FacePart::Static);
  s.parts.push_back(std::move(hair));

  MeshPart lips = lip(face, true);
  MeshPart lower = lip(face, false);
  lips.append(lower);
  for (size_t t = 0; t < lips.targetOffsets.size(); ++t)
    lips.targetOffsets[t].insert(lips.targetOffsets[t].end(), lower.targetOffsets[t].begin(), lower.targetOffsets[t].end());
  s.parts.push_back(std::move(lips));

  const float mz = face.mouthFrontZ(0.0f);
  MeshPart inside = ellipsoid({0.0f, face.mouthY, mz - 3.2f * face.mm}, kZ, kX, 1.6f * face.mm,
                              0.96f * face.mouthHalfWidth, 7.5f * face.mm, 28, 4, "mouth");
  addFaceTargets(inside, face, FacePart::MouthInside);
  s.parts.push_back(std::move(inside));

  MeshPart teeth = ellipsoid({0.0f, face.mouthY + 2.6f * face.mm, mz - 2.6f * face.mm}, kZ, kX, 1.3f * face.mm,
                             0.46f * face.mouthHalfWidth, 2.6f * face.mm, 24, 4, "teeth");
  addFaceTargets(teeth, face, FacePart::Static);
  s.parts.push_back(std::move(teeth));
  return s;
}

// An eyeball: white sclera, a slightly domed iris, a pupil; its front is +z.
Segment eyeball(const std::string& joint, const glm::vec3& c, float r) {
  Segment s{joint, {}, false};
  s.parts.push_back(ellipsoid(c, kZ, kX, r, r, r, 28, 10, "eye-white"));
  s.parts.push_back(ellipsoid(c + kZ * (0.866f * r), kZ, kX, 0.17f * r, 0.5f * r, 0.5f * r, 24, 4, "iris"));
  s.parts.push_back(ellipsoid(c + kZ * (1.03f * r), kZ, kX, 0.03f * r, 0.21f * r, 0.21f * r, 16, 3, "pupil"));
  return s;
}

// An eyelid: a thin curved shell round the eyeball between two elevations (degrees above
// the eye's horizontal). Closing moves its edge; the linear morph keeps the shell outside
// the eyeball because the shell is well clear of it.
std::vector<std::vector<glm::vec3>> lidRings(const glm::vec3& c, float r, float fixedEdge, float movingEdge,
                                             float radius, float thickness, glm::vec3& poleA, glm::vec3& poleB) {
  constexpr int kSections = 20, kAround = 12;
  const float span = glm::radians(62.0f);
  auto point = [&](float azimuth, float elevation, float rr) {
    return c + rr * glm::vec3(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                              std::cos(azimuth) * std::cos(elevation));
  };
  std::vector<std::vector<glm::vec3>> rings;
  for (int i = 1; i < kSections; ++i) {
    const float a = -span + 2.0f * span * float(i) / float(kSections);
    // Towards the eye's corners the lid narrows.
    const float taper = 1.0f - 0.55f * std::pow(std::fabs(a) / span, 2.0f);
    const float edge = fixedEdge + (movingEdge - fixedEdge) * taper;
    std::vector<glm::vec3> ring;
    for (int k = 0; k < kAround; ++k) {
      const float t = 2.0f * kPi * float(k) / float(kAround);
      const float e = glm::radians(fixedEdge + (edge - fixedEdge) * 0.5f * (1.0f + std::cos(t)));
      ring.push_back(point(a, e, (radius + thickness * std::sin(t)) * r));
    }
    rings.push_back(std::move(ring));
  }
  const float mid = glm::radians(fixedEdge + 0.25f * (movingEdge - fixedEdge));
  poleA = point(-span, mid, radius * r);
  poleB = point(span, mid, radius * r);
  return rings;
}

MeshPart eyelidShell(const glm::vec3& c, float r, bool upper) {
  const float fixedEdge = upper ? 64.0f : -58.0f;
  const float open = upper ? 20.0f : -21.0f, closed = upper ? -16.0f : -19.0f;
  const float radius = upper ? 1.18f : 1.13f, thickness = upper ? 0.06f : 0.05f;
  glm::vec3 a, b, a2, b2;
  const auto openRings = lidRings(c, r, fixedEdge, open, radius, thickness, a, b);
  const auto closedRings = lidRings(c, r, fixedEdge, closed, radius, thickness, a2, b2);
  MeshPart part = ringSurface(openRings, a, b, "skin");
  std::vector<glm::vec3> closing{a2 - a};
  for (size_t i = 0; i < openRings.size(); ++i)
    for (size_t k = 0; k < openRings[i].size(); ++k) closing.push_back(closedRings[i][k] - openRings[i][k]);
  closing.push_back(b2 - b);
  for (const std::string& t : faceTargetNames())
    part.targetOffsets.push_back(t == behavior::kBlink ? closing : std::vector<glm::vec3>(closing.size(), glm::vec3(0.0f)));
  return part;
}

Segment eyelids(const std::string& joint, const glm::vec3& c, float r) {
  Segment s{joint, {}, true};
  MeshPart lids = eyelidShell(c, r, true);
  MeshPart lower = eyelidShell(c, r, false);
  lids.append(lower);
  for (size_t t = 0; t < lids.targetOffsets.size(); ++t)
    lids.targetOffsets[t].insert(lids.targetOffsets[t].end(), lower.targetOffsets[t].begin(), lower.targetOffsets[t].end());
  s.parts.push_back(std::move(lids));
  return s;
}

// A brow: a tapering tube lying on the brow ridge.
Segment brow(const std::string& joint, const FaceFrame& face, int side) {
  Segment s{joint, {}, true};
  constexpr int kSections = 16, kAround = 10;
  std::vector<std::vector<glm::vec3>> rings;
  std::vector<float> along{0.0f};
  for (int i = 1; i < kSections; ++i) {
    const float t = float(i) / float(kSections);
    const glm::vec3 c = face.browPoint(side, t);
    const float ru = (2.6f - 1.3f * t) * face.mm, rv = 1.1f * face.mm;
    std::vector<glm::vec3> ring;
    for (int k = 0; k < kAround; ++k) {
      const float a = 2.0f * kPi * float(k) / float(kAround);
      ring.push_back(c + kY * (ru * std::cos(a)) + kZ * (rv * std::sin(a)));
    }
    rings.push_back(std::move(ring));
    along.push_back(t);
  }
  along.push_back(1.0f);
  MeshPart part = ringSurface(rings, face.browPoint(side, 0.0f), face.browPoint(side, 1.0f), "brows");
  for (const std::string& t : faceTargetNames()) {
    std::vector<glm::vec3> offsets;
    offsets.push_back(browOffset(face, t, side, 0.0f));
    for (size_t i = 1; i + 1 < along.size(); ++i)
      for (int k = 0; k < kAround; ++k) offsets.push_back(browOffset(face, t, side, along[i]));
    offsets.push_back(browOffset(face, t, side, 1.0f));
    part.targetOffsets.push_back(std::move(offsets));
  }
  s.parts.push_back(std::move(part));
  return s;
}

Segment jaw(const FaceFrame& face) {
  Segment s{"temporomandibular", {}, false};
  const float mz = face.mouthFrontZ(0.0f);
  s.parts.push_back(ellipsoid({0.0f, face.mouthY - 2.8f * face.mm, mz - 3.0f * face.mm}, kZ, kX, 1.3f * face.mm,
                              0.44f * face.mouthHalfWidth, 2.4f * face.mm, 24, 4, "teeth"));
  return s;
}

}  // namespace

std::vector<std::pair<std::string, float>> jawOpeningDegrees() {
  std::vector<std::pair<std::string, float>> out;
  for (const std::string& t : faceTargetNames())
    if (const float d = mouthShapeOf(t).jawDegrees; d != 0.0f) out.emplace_back(t, d);
  return out;
}

std::vector<Segment> buildHeadSegments(const BodyLandmarks& b, const std::vector<JointSpec>& joints) {
  const FaceFrame face(b);
  std::vector<Segment> out;
  out.push_back(faceSegment(b, face));
  out.push_back(eyeball("l_eyeball_joint", face.eye[0], face.eyeRadius));
  out.push_back(eyeball("r_eyeball_joint", face.eye[1], face.eyeRadius));
  out.push_back(eyelids("l_eyelid_joint", face.eye[0], face.eyeRadius));
  out.push_back(eyelids("r_eyelid_joint", face.eye[1], face.eyeRadius));
  out.push_back(brow("l_eyebrow_joint", face, 1));
  out.push_back(brow("r_eyebrow_joint", face, -1));
  out.push_back(jaw(face));
  return out;
}

}  // namespace animconv::figure
