#include "motion/face_motion.h"

#include <algorithm>
#include <cmath>

#include "behavior/face_vocabulary.h"
#include "core/json_document.h"
#include "motion/gaze_motion.h"
#include "motion/skeleton.h"
#include "motion/speed_limited_path.h"

namespace animconv::motion {

namespace {

constexpr double kJawOpenDegrees = 13;     // the widest viseme (D, "AA")
constexpr double kJawDropDegrees = 10;     // behavior::kJawDrop (AU26)
constexpr double kJawMaxDegrees = 25;
constexpr double kEyelidClosedDegrees = 55;
constexpr double kLipRestSeconds = 0.1;    // lips settle this fast where the score has no keys

}  // namespace

std::map<std::string, double> jawDegreesFromVisemes(const std::filesystem::path& path) {
  std::map<std::string, double> out;
  auto doc = JsonDocument::parseFile(path);
  for (const auto& [name, v] : doc->root()["visemes"].members())
    out[behavior::visemeTarget(name)] = kJawOpenDegrees * v.get("openness", 0.0, 0.0, 1.0);
  out[behavior::kJawDrop] = kJawDropDegrees;
  return out;
}

double actionEnvelope(const behavior::FacialAction& a, double t) {
  if (t <= a.start || t >= a.end) return 0;
  double peak = std::clamp(a.attackPeak, a.start, a.end);
  double relax = std::clamp(a.relax, peak, a.end);
  double u;
  if (t < peak) u = minimumJerk((t - a.start) / std::max(1e-6, peak - a.start));
  else if (t <= relax) u = 1;
  else u = 1 - minimumJerk((t - relax) / std::max(1e-6, a.end - relax));
  return std::clamp(a.amount, 0.0, 1.0) * u;
}

FaceMotion::FaceMotion(const behavior::AgentScore& score, std::map<std::string, double> jawDegrees)
    : score_(&score), jawDegrees_(std::move(jawDegrees)) {}

MorphWeights FaceMotion::weights(double t) const {
  MorphWeights w;
  // Action units: overlapping actions of one unit take the stronger.
  for (const auto& a : score_->face) {
    double v = actionEnvelope(a, t);
    double& slot = w[a.au];
    slot = std::max(slot, v);
  }
  // Lip shapes: the keys are at the frame rate; between keys, linear.
  const auto& lips = score_->lips;
  if (!lips.empty()) {
    auto it = std::upper_bound(lips.begin(), lips.end(), t,
                               [](double x, const behavior::LipKey& k) { return x < k.time; });
    const behavior::LipKey* a = it == lips.begin() ? &*it : &*(it - 1);
    const behavior::LipKey* b = it == lips.end() ? a : &*it;
    double wa, wb;
    if (b == a) {  // before the first key or after the last: the lips come to rest
      wa = std::max(0.0, 1 - std::abs(t - a->time) / kLipRestSeconds), wb = 0;
    } else if (b->time - a->time > 2 * kLipRestSeconds) {  // a gap in the keys: rest between
      wa = std::max(0.0, 1 - (t - a->time) / kLipRestSeconds);
      wb = std::max(0.0, 1 - (b->time - t) / kLipRestSeconds);
    } else {
      wb = std::clamp((t - a->time) / (b->time - a->time), 0.0, 1.0), wa = 1 - wb;
    }
    std::map<std::string, double> mix;
    for (const auto& [v, x] : a->weights) mix[v] += wa * x;
    for (const auto& [v, x] : b->weights) mix[v] += wb * x;
    for (const auto& [v, x] : mix) w[behavior::visemeTarget(v)] = std::clamp(x, 0.0, 1.0);
  }
  return w;
}

void FaceMotion::applyJoints(const Skeleton& sk, const MorphWeights& w, Pose& pose) const {
  auto weight = [&](const std::string& n) {
    auto it = w.find(n);
    return it == w.end() ? 0.0 : it->second;
  };
  double jaw = 0;
  for (const auto& [target, degrees] : jawDegrees_) jaw += weight(target) * degrees;
  jaw = std::min(jaw, kJawMaxDegrees);
  // Opening turns the chin down: about +x at rest.
  if (int j = sk.find("temporomandibular"); j >= 0) {
    Quat q = restAxesRotation(sk, j, glm::angleAxis(glm::radians(jaw), Vec3(1, 0, 0)));
    if (const auto& lim = sk.joint(j).limits) q = clampToRange(*lim, q);
    pose.rotations[static_cast<size_t>(j)] = q;
  }
  // A blink closes the upper lids (§4.9: blinks synchronized at the phoneme level).
  double lid = kEyelidClosedDegrees * weight(behavior::kBlink);
  for (const char* name : {"l_eyelid_joint", "r_eyelid_joint"}) {
    int j = sk.find(name);
    if (j < 0) continue;
    Quat q = restAxesRotation(sk, j, glm::angleAxis(glm::radians(lid), Vec3(1, 0, 0)));
    if (const auto& lim = sk.joint(j).limits) q = clampToRange(*lim, q);
    pose.rotations[static_cast<size_t>(j)] = q;
  }
}

}  // namespace animconv::motion
