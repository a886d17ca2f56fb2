#include "figure/segments.h"

#include <stdexcept>

#include <glm/geometric.hpp>

#include "figure/primitives.h"

namespace animconv::figure {
namespace {

const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// The torso is lofted in four pieces that overlap at the spine joints, so bending opens no
// gap. Stations: height fraction, half-width, half-depth, forward shift (V = -z here).
// One piece, lofted up the body's axis from y0 to y1 (metres); each station's t is given as a
// fraction of the body's height and placed between the piece's ends.
Segment torsoPiece(const char* joint, float height, float y0, float y1, std::vector<Station> stations,
                   float capFraction, const char* material) {
  for (auto& st : stations) st.t = (st.t * height - y0) / (y1 - y0);
  Segment s{joint, {}, false};
  addPart(s, loft({0, y0, 0}, {0, y1, 0}, kX, stations, capFraction, 40, material));
  return s;
}

Segment pelvis(const BodyLandmarks& b) {
  const float H = b.height, hw = b.hipHalfWidth, hd = 0.060f * H * b.girth;
  const float y0 = b.crotchY - 0.01f * H, y1 = 0.612f * H;
  return torsoPiece("sacroiliac", H, y0, y1,
                    {{0.472f, 0.55f * hw, 0.62f * hd, 2.4f, 0.0f},
                     {0.500f, 0.86f * hw, 0.86f * hd, 2.6f, 0.0f},
                     {0.530f, 0.98f * hw, 0.96f * hd, 2.6f, 0.0f},
                     {0.565f, 0.93f * hw, 0.96f * hd, 2.6f, -0.2f * b.bellyDepth},
                     {0.605f, b.waistHalfWidth, 0.95f * hd + 0.5f * b.bellyDepth, 2.4f, -0.5f * b.bellyDepth}},
                    0.45f, "trousers");
}

Segment abdomen(const BodyLandmarks& b) {
  const float H = b.height, hd = 0.057f * H * b.girth, bd = b.bellyDepth;
  const float cw = b.chestHalfWidth, cd = b.chestHalfDepth;
  const float y0 = 0.585f * H, y1 = 0.725f * H;
  // The top covers the chest's rounded lower end and goes just inside the chest where both
  // run straight, so the two meet at a shallow angle and show no seam (the belly, when there
  // is one, curves in under the chest).
  return torsoPiece("vl5", H, y0, y1,
                    {{0.590f, b.waistHalfWidth * 0.98f, hd + 0.5f * bd, 2.4f, -0.5f * bd},
                     {0.630f, b.waistHalfWidth * 1.02f + 0.2f * bd, hd + bd, 2.4f, -0.9f * bd},
                     {0.660f, 0.5f * (b.waistHalfWidth + cw) + 0.2f * bd, hd + 0.85f * bd, 2.4f, -0.75f * bd},
                     {0.685f, 0.97f * cw + 0.1f * bd, 0.98f * cd + 0.4f * bd, 2.4f, -0.35f * bd},
                     {0.720f, 0.975f * cw, 0.975f * cd, 2.4f, -0.03f * cd}},
                    0.3f, "shirt");
}

Segment chest(const BodyLandmarks& b) {
  const float H = b.height, cw = b.chestHalfWidth, cd = b.chestHalfDepth;
  const float y0 = 0.680f * H, y1 = 0.800f * H;
  return torsoPiece("vt10", H, y0, y1,
                    {{0.685f, 0.96f * cw, 0.97f * cd, 2.4f, 0.0f},
                     {0.730f, cw, cd, 2.4f, -0.05f * cd},
                     {0.770f, 1.02f * cw, 1.02f * cd, 2.5f, -0.08f * cd},
                     {0.798f, 1.02f * cw, 0.98f * cd, 2.5f, -0.06f * cd}},
                    0.3f, "shirt");
}

// The shoulder yoke: from the chest up to the base of the neck, as wide as the shoulders.
Segment yoke(const BodyLandmarks& b) {
  const float H = b.height, cw = b.chestHalfWidth, cd = b.chestHalfDepth;
  const float y0 = 0.770f * H, y1 = 0.846f * H;
  return torsoPiece("vt1", H, y0, y1,
                    {{0.775f, 1.02f * cw, 1.0f * cd, 2.5f, -0.08f * cd},
                     {0.800f, 0.5f * (cw + b.shoulderX), 0.92f * cd, 2.8f, -0.02f * cd},
                     {0.818f, 0.92f * b.shoulderX, 0.78f * cd, 3.0f, 0.06f * cd},
                     {0.834f, 0.55f * b.shoulderX, 0.62f * cd, 2.4f, 0.10f * cd},
                     {0.844f, 1.25f * b.neckRadius, 1.1f * b.neckRadius, 2.0f, 0.15f * cd}},
                    0.4f, "shirt");
}

Segment neck(const BodyLandmarks& b, const std::vector<JointSpec>& j) {
  Segment s{"vc4", {}, false};
  const glm::vec3 base(0.0f, b.vt1Y + 0.012f * b.height, 0.4f * b.spineZ);
  const glm::vec3 top(0.0f, b.chinY + 0.22f * b.headHeight, b.headCentreZ - 0.15f * b.headHalfDepth);
  addPart(s, capsule(base, top, b.neckRadius, 0.92f * b.neckRadius, kX, 28, "skin"));
  return s;
}

void arm(std::vector<Segment>& out, const BodyLandmarks& b, const std::vector<JointSpec>& j, const std::string& p) {
  const JointSpec& clav = jointNamed(j, p + "sternoclavicular");
  const JointSpec& sh = jointNamed(j, p + "shoulder");
  const JointSpec& el = jointNamed(j, p + "elbow");
  const JointSpec& wr = jointNamed(j, p + "radiocarpal");
  Segment c{clav.name, {}, false};
  addPart(c, capsule(clav.position, sh.position, 0.45f * b.upperArmRadius, 0.8f * b.upperArmRadius, kZ, 20, "shirt"));
  out.push_back(std::move(c));
  Segment u{sh.name, {}, false};
  const float R = b.upperArmRadius;
  addPart(u, loft(sh.position + glm::vec3(0, 0.2f * R, 0), el.position, kZ,
                  {{0.0f, 1.08f * R, 1.12f * R, 2.0f, 0.0f},
                   {0.25f, 1.0f * R, 1.02f * R, 2.0f, 0.0f},
                   {0.7f, 0.88f * R, 0.86f * R, 2.0f, 0.0f},
                   {1.0f, 0.98f * b.forearmRadius, 0.95f * b.forearmRadius, 2.0f, 0.0f}},
                  1.0f, 28, "shirt"));
  out.push_back(std::move(u));
  Segment f{el.name, {}, false};
  const float F = b.forearmRadius;
  addPart(f, loft(el.position, wr.position, kZ,
                  {{0.0f, 0.95f * F, 0.92f * F, 2.0f, 0.0f},
                   {0.25f, 1.05f * F, 0.95f * F, 2.0f, 0.0f},
                   {1.0f, 1.1f * b.wristRadius, 0.85f * b.wristRadius, 2.0f, 0.0f}},
                  1.0f, 28, "shirt"));
  out.push_back(std::move(f));
}

void hand(std::vector<Segment>& out, const BodyLandmarks& b, const std::vector<JointSpec>& j, const std::string& p) {
  const JointSpec& wr = jointNamed(j, p + "radiocarpal");
  Segment palm{wr.name, {}, false};
  const glm::vec3 knuckles = wr.end;
  const float W = 0.5f * b.palmWidth, T = 0.5f * b.palmThickness;
  // The wrist: short and inside the sleeve's end, so a bent wrist does not push skin through it.
  addPart(palm, capsule(wr.position + glm::vec3(0, 0.004f * b.height, 0), wr.position - glm::vec3(0, 0.01f * b.height, 0),
                        0.78f * b.wristRadius, 0.82f * b.wristRadius, kZ, 20, "skin"));
  addPart(palm, loft(wr.position - glm::vec3(0, 0.004f * b.height, 0), knuckles, kZ,
                     {{0.0f, 0.72f * W, 0.85f * T, 2.6f, 0.0f},
                      {0.3f, 0.95f * W, 1.0f * T, 3.0f, 0.0f},
                      {0.85f, 1.02f * W, 0.95f * T, 3.2f, 0.0f},
                      {1.0f, 0.98f * W, 0.85f * T, 3.0f, 0.0f}},
                     0.7f, 28, "skin"));
  out.push_back(std::move(palm));
  const float fingerScale[6] = {0, 1.25f, 1.0f, 1.02f, 0.96f, 0.84f};
  for (int n = 1; n <= 5; ++n) {
    const std::string k = std::to_string(n);
    const float r = b.fingerRadius * fingerScale[n];
    std::vector<std::string> chain;
    if (n == 1) chain = {p + "carpometacarpal_1", p + "metacarpophalangeal_1", p + "carpal_interphalangeal_1"};
    else chain = {p + "metacarpophalangeal_" + k, p + "carpal_proximal_interphalangeal_" + k,
                  p + "carpal_distal_interphalangeal_" + k};
    for (size_t i = 0; i < chain.size(); ++i) {
      const JointSpec& js = jointNamed(j, chain[i]);
      const float r0 = r * (1.0f - 0.07f * float(i)) * (n == 1 && i == 0 ? 1.35f : 1.0f);
      const float r1 = r * (1.0f - 0.07f * float(i + 1)) * (i + 1 == chain.size() ? 0.9f : 1.0f);
      Segment s{js.name, {}, false};
      const glm::vec3 dir = glm::normalize(js.end - js.position);
      const glm::vec3 tip = js.end - dir * (i + 1 == chain.size() ? r1 : 0.0f);
      addPart(s, capsule(js.position, tip, r0, r1, kZ, 14, "skin"));
      out.push_back(std::move(s));
    }
  }
}

void leg(std::vector<Segment>& out, const BodyLandmarks& b, const std::vector<JointSpec>& j, const std::string& p) {
  const JointSpec& hip = jointNamed(j, p + "hip");
  const JointSpec& knee = jointNamed(j, p + "knee");
  const JointSpec& ankle = jointNamed(j, p + "talocrural");
  Segment thigh{hip.name, {}, false};
  addPart(thigh, loft(hip.position + glm::vec3(0, 0.025f * b.height, 0), knee.position, kZ,
                      {{0.0f, b.thighRadius, 1.02f * b.thighRadius, 2.0f, 0.0f},
                       {0.35f, 0.94f * b.thighRadius, 0.95f * b.thighRadius, 2.0f, 0.0f},
                       {1.0f, 1.05f * b.kneeRadius, 1.08f * b.kneeRadius, 2.0f, 0.0f}},
                      1.0f, 28, "trousers"));
  out.push_back(std::move(thigh));
  Segment shank{knee.name, {}, false};
  // V = dir x side = (-y) x z = -x here, so a calf bulges backwards through the U axis... keep it round.
  addPart(shank, loft(knee.position, ankle.position, kX,
                      {{0.0f, b.kneeRadius, b.kneeRadius, 2.0f, 0.0f},
                       {0.28f, 1.0f * b.calfRadius, 1.06f * b.calfRadius, 2.0f, 0.0f},
                       {0.75f, 0.72f * b.calfRadius, 0.75f * b.calfRadius, 2.0f, 0.0f},
                       {1.0f, 1.25f * b.ankleRadius, 1.25f * b.ankleRadius, 2.0f, 0.0f}},
                      1.0f, 28, "trousers"));
  out.push_back(std::move(shank));
  Segment foot{ankle.name, {}, false};
  const float H = b.height, fw = b.footHalfWidth;
  const float x = ankle.position.x;
  const float cap = 0.012f * H;
  const glm::vec3 heel(x, 0.0f, -b.heelBack + cap), toe(x, 0.0f, b.footLength - b.heelBack - cap);
  // Along +z with side x, V = z x x = +y: offsetV lifts each station so the sole is at y = 0.
  addPart(foot, loft(heel, toe, kX,
                     {{0.0f, 0.62f * fw, 0.030f * H, 2.4f, 0.030f * H},
                      {0.22f, 0.82f * fw, 0.036f * H, 2.4f, 0.036f * H},
                      {0.55f, 0.95f * fw, 0.022f * H, 2.6f, 0.022f * H},
                      {0.82f, 1.0f * fw, 0.016f * H, 2.6f, 0.016f * H},
                      {1.0f, 0.80f * fw, 0.013f * H, 2.4f, 0.013f * H}},
                     0.9f, 28, "shoes"));
  addPart(foot, capsule(ankle.position + glm::vec3(0, 0.012f * H, 0), ankle.position - glm::vec3(0, 0.02f * H, -0.005f * H),
                        1.1f * b.ankleRadius, 1.1f * b.ankleRadius, kZ, 20, "shoes"));
  out.push_back(std::move(foot));
}

}  // namespace

const JointSpec& jointNamed(const std::vector<JointSpec>& joints, const std::string& name) {
  for (const JointSpec& j : joints)
    if (j.name == name) return j;
  throw std::logic_error("figure: no joint " + name);
}

void addPart(Segment& segment, MeshPart part) {
  for (MeshPart& existing : segment.parts)
    if (existing.material == part.material) {
      existing.append(part);
      return;
    }
  segment.parts.push_back(std::move(part));
}

std::vector<Segment> buildBodySegments(const BodyLandmarks& b, const std::vector<JointSpec>& j) {
  std::vector<Segment> out;
  out.push_back(pelvis(b));
  out.push_back(abdomen(b));
  out.push_back(chest(b));
  out.push_back(yoke(b));
  out.push_back(neck(b, j));
  for (const char* side : {"l_", "r_"}) {
    arm(out, b, j, side);
    hand(out, b, j, side);
    leg(out, b, j, side);
  }
  return out;
}

}  // namespace animconv::figure
