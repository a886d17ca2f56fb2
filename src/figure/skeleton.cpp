#include "figure/skeleton.h"

#include <glm/geometric.hpp>

namespace animconv::figure {
namespace {

// Ranges of motion for the figure's LEFT side (x to the figure's left, y up, z forward):
// flexing the hanging arm forward is a negative x rotation, raising it sideways a positive z.
const RangeOfMotion kFree{{-180, 180}, {-180, 180}, {-180, 180}};
const RangeOfMotion kPelvis{{-15, 15}, {-15, 15}, {-10, 10}};
const RangeOfMotion kLumbar{{-20, 45}, {-20, 20}, {-20, 20}};
const RangeOfMotion kThoracic{{-15, 30}, {-25, 25}, {-15, 15}};
const RangeOfMotion kNeck{{-45, 55}, {-70, 70}, {-35, 35}};
const RangeOfMotion kSkull{{-25, 25}, {-20, 20}, {-15, 15}};
const RangeOfMotion kHip{{-120, 30}, {-40, 45}, {-30, 45}};
const RangeOfMotion kKnee{{0, 150}, {-10, 10}, {0, 0}};
const RangeOfMotion kAnkle{{-20, 50}, {-15, 15}, {-25, 25}};
const RangeOfMotion kClavicle{{-5, 5}, {-25, 15}, {-10, 30}};
const RangeOfMotion kShoulder{{-180, 60}, {-90, 90}, {-40, 170}};
const RangeOfMotion kElbow{{-150, 0}, {-90, 90}, {0, 0}};
const RangeOfMotion kWrist{{-20, 35}, {-10, 10}, {-80, 70}};
const RangeOfMotion kMetacarpal{{-5, 5}, {-5, 5}, {-15, 5}};
const RangeOfMotion kKnuckle{{-15, 15}, {-5, 5}, {-90, 20}};
const RangeOfMotion kProximal{{0, 0}, {-5, 5}, {-110, 0}};
const RangeOfMotion kDistal{{0, 0}, {-5, 5}, {-80, 0}};
const RangeOfMotion kThumbBase{{-45, 45}, {-45, 45}, {-60, 25}};
const RangeOfMotion kThumbKnuckle{{-10, 10}, {-10, 10}, {-60, 10}};
const RangeOfMotion kThumbTip{{0, 0}, {-5, 5}, {-80, 15}};
const RangeOfMotion kEyeball{{-30, 30}, {-40, 40}, {0, 0}};
const RangeOfMotion kEyelid{{-15, 70}, {0, 0}, {0, 0}};
const RangeOfMotion kEyebrow{{-10, 10}, {0, 0}, {-20, 20}};
const RangeOfMotion kJaw{{-2, 30}, {-6, 6}, {-5, 5}};

class SkeletonBuilder {
 public:
  int add(const std::string& name, int parent, glm::vec3 position, glm::vec3 end, RangeOfMotion limits) {
    joints_.push_back({name, parent, position, end, limits});
    return int(joints_.size()) - 1;
  }
  std::vector<JointSpec> take() { return std::move(joints_); }

 private:
  std::vector<JointSpec> joints_;
};

RangeOfMotion sided(const RangeOfMotion& left, float side) { return side > 0 ? left : mirrored(left); }

void addLeg(SkeletonBuilder& s, int sacroiliac, const BodyLandmarks& b, float side, const std::string& p) {
  const glm::vec3 hip(side * b.hipX, b.hipY, 0.0f);
  const glm::vec3 knee(side * b.hipX, b.kneeY, 0.0f);
  const glm::vec3 ankle(side * b.hipX, b.ankleY, 0.0f);
  const glm::vec3 toe(side * b.hipX, 0.012f * b.height, b.footLength - b.heelBack);
  const int h = s.add(p + "hip", sacroiliac, hip, knee, sided(kHip, side));
  const int k = s.add(p + "knee", h, knee, ankle, sided(kKnee, side));
  s.add(p + "talocrural", k, ankle, toe, sided(kAnkle, side));
}

// Fingers hang down (-y) in the rest pose, palm towards the thigh, index finger forward.
void addHand(SkeletonBuilder& s, int wristJoint, glm::vec3 wrist, const BodyLandmarks& b, float side,
             const std::string& p) {
  const float fingerZ[4] = {0.36f, 0.12f, -0.12f, -0.36f};
  const float knuckleDepth[4] = {0.97f, 1.0f, 0.96f, 0.88f};
  const float fingerScale[4] = {0.92f, 1.0f, 0.94f, 0.76f};
  const float middleFinger = b.handLength - b.palmLength;
  // Thumb: from the palm's front edge, pointing down, forward and a little palmwards.
  const glm::vec3 thumbDir = glm::normalize(glm::vec3(-side * 0.30f, -0.78f, 0.55f));
  const glm::vec3 cmc1 = wrist + glm::vec3(-side * 0.2f * b.palmThickness, -0.18f * b.palmLength, 0.36f * b.palmWidth);
  const glm::vec3 mcp1 = cmc1 + thumbDir * (0.40f * b.palmLength + 0.004f * b.height);
  const glm::vec3 ip1 = mcp1 + thumbDir * (0.0175f * b.height);
  const glm::vec3 tip1 = ip1 + thumbDir * (0.0160f * b.height);
  const int t0 = s.add(p + "carpometacarpal_1", wristJoint, cmc1, mcp1, sided(kThumbBase, side));
  const int t1 = s.add(p + "metacarpophalangeal_1", t0, mcp1, ip1, sided(kThumbKnuckle, side));
  s.add(p + "carpal_interphalangeal_1", t1, ip1, tip1, sided(kThumbTip, side));
  for (int f = 0; f < 4; ++f) {
    const std::string n = std::to_string(f + 2);
    const float z = fingerZ[f] * b.palmWidth;
    const float len = fingerScale[f] * middleFinger;
    const glm::vec3 cmc = wrist + glm::vec3(0.0f, -0.22f * b.palmLength, 0.7f * z);
    const glm::vec3 mcp = wrist + glm::vec3(0.0f, -knuckleDepth[f] * b.palmLength, z);
    const glm::vec3 pip = mcp + glm::vec3(0.0f, -0.47f * len, 0.0f);
    const glm::vec3 dip = pip + glm::vec3(0.0f, -0.29f * len, 0.0f);
    const glm::vec3 tip = dip + glm::vec3(0.0f, -0.24f * len, 0.0f);
    const int c = s.add(p + "carpometacarpal_" + n, wristJoint, cmc, mcp, sided(kMetacarpal, side));
    const int m = s.add(p + "metacarpophalangeal_" + n, c, mcp, pip, sided(kKnuckle, side));
    const int q = s.add(p + "carpal_proximal_interphalangeal_" + n, m, pip, dip, sided(kProximal, side));
    s.add(p + "carpal_distal_interphalangeal_" + n, q, dip, tip, sided(kDistal, side));
  }
}

void addArm(SkeletonBuilder& s, int vt1, const BodyLandmarks& b, float side, const std::string& p) {
  const glm::vec3 clavicle(side * b.clavicleX, b.clavicleY, b.clavicleZ);
  const glm::vec3 shoulder(side * b.shoulderX, b.shoulderY, 0.0f);
  const glm::vec3 elbow = shoulder - glm::vec3(0.0f, b.upperArm, 0.0f);
  const glm::vec3 wrist = elbow - glm::vec3(0.0f, b.forearm, 0.0f);
  const glm::vec3 knuckles = wrist - glm::vec3(0.0f, b.palmLength, 0.0f);
  const int c = s.add(p + "sternoclavicular", vt1, clavicle, shoulder, sided(kClavicle, side));
  const int sh = s.add(p + "shoulder", c, shoulder, elbow, sided(kShoulder, side));
  const int e = s.add(p + "elbow", sh, elbow, wrist, sided(kElbow, side));
  const int w = s.add(p + "radiocarpal", e, wrist, knuckles, sided(kWrist, side));
  addHand(s, w, wrist, b, side, p);
}

void addHead(SkeletonBuilder& s, int skullbase, const BodyLandmarks& b) {
  for (float side : {1.0f, -1.0f}) {
    const std::string p = side > 0 ? "l_" : "r_";
    const glm::vec3 eye(side * b.eyeX, b.eyeY, b.eyeZ);
    const glm::vec3 gaze = eye + glm::vec3(0.0f, 0.0f, b.eyeRadius);
    s.add(p + "eyeball_joint", skullbase, eye, gaze, kEyeball);
    s.add(p + "eyelid_joint", skullbase, eye, gaze, kEyelid);
  }
  for (float side : {1.0f, -1.0f}) {
    const std::string p = side > 0 ? "l_" : "r_";
    const glm::vec3 brow(side * b.eyeX, b.eyeY + 1.9f * b.eyeRadius, b.eyeZ + 0.9f * b.eyeRadius);
    s.add(p + "eyebrow_joint", skullbase, brow, brow + glm::vec3(side * 1.6f * b.eyeRadius, 0, 0), sided(kEyebrow, side));
  }
  const glm::vec3 jaw(0.0f, b.chinY + 0.40f * b.headHeight, b.headCentreZ + 0.05f * b.headHalfDepth);
  const glm::vec3 chin(0.0f, b.chinY, b.headCentreZ + 0.85f * b.headHalfDepth);
  s.add("temporomandibular", skullbase, jaw, chin, kJaw);
}

}  // namespace

std::vector<JointSpec> buildSkeleton(const BodyLandmarks& b) {
  SkeletonBuilder s;
  const glm::vec3 pelvis(0.0f, b.rootY, 0.0f);
  const int root = s.add("humanoid_root", -1, pelvis, pelvis, kFree);
  const int sacroiliac = s.add("sacroiliac", root, pelvis, glm::vec3(0.0f, b.crotchY, 0.0f), kPelvis);
  addLeg(s, sacroiliac, b, 1.0f, "l_");
  addLeg(s, sacroiliac, b, -1.0f, "r_");
  const glm::vec3 vl5(0.0f, b.vl5Y, b.spineZ);
  const glm::vec3 vt10(0.0f, b.vt10Y, b.spineZ);
  const glm::vec3 vt1(0.0f, b.vt1Y, b.spineZ);
  const glm::vec3 vc4(0.0f, b.vc4Y, 0.6f * b.spineZ);
  const glm::vec3 skull(0.0f, b.skullbaseY, b.headCentreZ - 0.25f * b.headHalfDepth);
  const int l5 = s.add("vl5", root, vl5, vt10, kLumbar);
  const int t10 = s.add("vt10", l5, vt10, vt1, kThoracic);
  const int t1 = s.add("vt1", t10, vt1, vc4, kThoracic);
  const int c4 = s.add("vc4", t1, vc4, skull, kNeck);
  const int sk = s.add("skullbase", c4, skull, glm::vec3(0.0f, b.height, b.headCentreZ), kSkull);
  addHead(s, sk, b);
  addArm(s, t1, b, 1.0f, "l_");
  addArm(s, t1, b, -1.0f, "r_");
  return s.take();
}

}  // namespace animconv::figure
