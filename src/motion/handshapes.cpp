#include "motion/handshapes.h"

#include <cmath>

#include "core/error.h"
#include "core/json_document.h"

namespace animconv::motion {

namespace {

const std::array<const char*, 5> kFingers = {"thumb", "index", "middle", "ring", "little"};
const std::array<const char*, 4> kThumbFields = {"cmcFlexion", "cmcAbduction", "mcp", "ip"};
const std::array<const char*, 4> kFingerFields = {"mcp", "spread", "pip", "dip"};

// Missing phases keep `defaults`; each degree lies in 0..1.
Relaxation parseRelaxation(const JsonNode& node, const Relaxation& defaults) {
  node.allowOnly({"description", "stroke", "hold"});
  Relaxation r;
  r.stroke = node.get("stroke", defaults.stroke, 0.0, 1.0);
  r.hold = node.get("hold", defaults.hold, 0.0, 1.0);
  return r;
}

HandAngles parseShape(const JsonNode& node) {
  std::vector<std::string> allowed(kFingers.begin(), kFingers.end());
  allowed.push_back("description");
  allowed.push_back("relaxation");
  node.allowOnly(allowed);
  HandAngles a{};
  for (size_t f = 0; f < 5; ++f) {
    JsonNode finger = node[kFingers[f]];
    const auto& fields = f == 0 ? kThumbFields : kFingerFields;
    finger.allowOnly(std::vector<std::string>(fields.begin(), fields.end()));
    for (size_t k = 0; k < 4; ++k) a[f][k] = finger.get(fields[k], 0.0, -90.0, 120.0);
  }
  return a;
}

void setJoint(const Skeleton& sk, const std::string& name, const Quat& worldDelta, Pose& pose) {
  int j = sk.find(name);
  if (j < 0) return;  // a figure with fewer finger joints
  // A rotation given about rest-world axes, carried into the joint's own frame.
  const Quat& rw = sk.restWorldRotation()[static_cast<size_t>(j)];
  pose.rotations[static_cast<size_t>(j)] = glm::normalize(glm::inverse(rw) * worldDelta * rw);
}

}  // namespace

HandAngles blend(const HandAngles& a, const HandAngles& b, double t) {
  HandAngles r{};
  for (size_t f = 0; f < 5; ++f)
    for (size_t k = 0; k < 4; ++k) r[f][k] = a[f][k] + t * (b[f][k] - a[f][k]);
  return r;
}

double largestDifference(const HandAngles& a, const HandAngles& b) {
  double m = 0;
  for (size_t f = 0; f < 5; ++f)
    for (size_t k = 0; k < 4; ++k) m = std::max(m, std::abs(a[f][k] - b[f][k]));
  return m;
}

HandshapeLibrary HandshapeLibrary::load(const std::filesystem::path& path) {
  return parse(JsonDocument::parseFile(path)->root());
}

HandshapeLibrary HandshapeLibrary::parse(const JsonNode& root) {
  root.allowOnly({"description", "neutral", "relaxation", "shapes"});
  HandshapeLibrary lib;
  lib.neutral_ = root.get("neutral", std::string("relaxed"));
  if (root.has("relaxation")) lib.relaxation_ = parseRelaxation(root["relaxation"], Relaxation{});
  JsonNode shapes = root["shapes"];
  for (const auto& [name, node] : shapes.members()) {
    lib.shapes_[name] = parseShape(node);
    if (node.has("relaxation")) lib.ownRelaxation_[name] = parseRelaxation(node["relaxation"], lib.relaxation_);
  }
  if (!lib.has(lib.neutral_)) root["neutral"].fail("expected the name of a shape in 'shapes'");
  return lib;
}

std::vector<std::string> HandshapeLibrary::names() const {
  std::vector<std::string> out;
  for (const auto& [name, angles] : shapes_) out.push_back(name);
  return out;
}

const HandAngles& HandshapeLibrary::shape(const std::string& name) const {
  auto it = shapes_.find(name);
  if (it == shapes_.end()) throw Error("handshape '" + name + "' is not in models/handshapes.json");
  return it->second;
}

const Relaxation& HandshapeLibrary::relaxation(const std::string& name) const {
  auto it = ownRelaxation_.find(name);
  return it == ownRelaxation_.end() ? relaxation_ : it->second;
}

HandAngles HandshapeLibrary::relaxed(const std::string& name, double relaxation) const {
  return blend(shape(name), neutral(), relaxation);
}

void applyHandshape(const Skeleton& sk, Side side, const HandAngles& a, Pose& pose) {
  const std::string p = sideName(side);
  const Vec3 fingerDir = restFingerDirection();
  const Vec3 palm = restPalmDirection(side);
  const Vec3 flexAxis = glm::normalize(glm::cross(fingerDir, palm));          // curls toward the palm
  const Vec3 spreadAxis = glm::normalize(glm::cross(fingerDir, Vec3(0, 0, 1)));  // toward the thumb (+Z at rest)
  auto flex = [&](double deg) { return glm::angleAxis(glm::radians(deg), flexAxis); };
  auto spread = [&](double deg) { return glm::angleAxis(glm::radians(deg), spreadAxis); };

  // The thumb: abduction lifts it off the palm, flexion brings it across.
  setJoint(sk, p + "_carpometacarpal_1", flex(a[0][0]) * spread(a[0][1]), pose);
  setJoint(sk, p + "_metacarpophalangeal_1", flex(a[0][2]), pose);
  setJoint(sk, p + "_carpal_interphalangeal_1", flex(a[0][3]), pose);
  for (int f = 1; f < 5; ++f) {
    const std::string n = std::to_string(f + 1);
    const auto& v = a[static_cast<size_t>(f)];
    setJoint(sk, p + "_metacarpophalangeal_" + n, flex(v[0]) * spread(v[1]), pose);
    setJoint(sk, p + "_carpal_proximal_interphalangeal_" + n, flex(v[2]), pose);
    setJoint(sk, p + "_carpal_distal_interphalangeal_" + n, flex(v[3]), pose);
  }
}

}  // namespace animconv::motion
