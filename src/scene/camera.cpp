#include "scene/camera.h"

#include <algorithm>

#include <fmt/core.h>

namespace animconv::scene {

namespace {

Vec3 parsePoint(const JsonNode& n) {
  if (!n.isArray() || n.size() != 3) n.fail("expected an array of three numbers [x, y, z]");
  return {n.at(0).asNumber(-1e3, 1e3), n.at(1).asNumber(-1e3, 1e3), n.at(2).asNumber(-1e3, 1e3)};
}

// A shot length in seconds: at least one frame, at most a minute.
double parseShotLength(const JsonNode& n, double fps) {
  const double v = n.asNumber();
  const double frame = 1.0 / fps;
  if (v < frame || v > 60)
    n.fail(fmt::format("expected a shot length in seconds from one frame ({:.4g} s at {:g} fps) to 60, found {:g}",
                       frame, fps, v));
  return v;
}

void parseFixed(const JsonNode& n, Camera& c) {
  if (n.has("position") != n.has("target"))
    n.fail(n.has("position") ? "a fixed camera with a 'position' also needs a 'target'"
                             : "a fixed camera with a 'target' also needs a 'position'");
  if (!n.has("position")) {
    if (n.has("fov")) n["fov"].fail("the default two-shot chooses its own field of view; give a position and target too");
    return;  // the default two-shot
  }
  c.position = parsePoint(n["position"]);
  c.target = parsePoint(n["target"]);
  c.fovDegrees = n.get("fov", 40.0, 5.0, 120.0);
  c.isDefault = false;
}

void parseAuto(const JsonNode& n, Camera& c, double fps) {
  n.allowOnly({"direction", "shots", "minShot", "minReactionShot", "stream"});
  if (auto shots = n.find("shots")) {
    if (!shots->isArray() || shots->size() == 0) shots->fail("expected a non-empty array of shot kinds");
    c.shotKinds.clear();
    for (const auto& s : shots->items()) {
      std::string kind = s.asEnum(kShotKinds);
      if (std::find(c.shotKinds.begin(), c.shotKinds.end(), kind) != c.shotKinds.end())
        s.fail("shot kind '" + kind + "' is listed twice");
      c.shotKinds.push_back(std::move(kind));
    }
  }
  if (auto m = n.find("minShot")) c.minShotSeconds = parseShotLength(*m, fps);
  if (auto m = n.find("minReactionShot")) c.minReactionSeconds = parseShotLength(*m, fps);
  if (auto s = n.find("stream")) c.stream = s->asNonEmptyString();
}

}  // namespace

bool Camera::allows(const std::string& kind) const {
  return std::find(shotKinds.begin(), shotKinds.end(), kind) != shotKinds.end();
}

Camera parseCamera(const JsonNode& n, double fps) {
  if (!n.isObject()) n.fail("expected a camera object: {\"direction\": \"auto\"} or a position and target");
  Camera c;
  const std::string direction = n.has("direction") ? n["direction"].asEnum({"fixed", "auto"}) : "fixed";
  if (direction == "auto") {
    c.direction = CameraDirection::Auto;
    parseAuto(n, c, fps);
  } else {
    n.allowOnly({"direction", "position", "target", "fov"});
    parseFixed(n, c);
  }
  return c;
}

}  // namespace animconv::scene
