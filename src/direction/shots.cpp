#include "direction/shots.h"

#include <algorithm>

#include <fmt/core.h>

#include "core/json_document.h"
#include "core/json_io.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace animconv::direction {

namespace {

Json pointJson(const Point& p) { return Json::array({p[0], p[1], p[2]}); }

Point parsePoint(const JsonNode& n) {
  if (!n.isArray() || n.size() != 3) n.fail("expected an array of three numbers [x, y, z]");
  return {n.at(0).asNumber(-1e4, 1e4), n.at(1).asNumber(-1e4, 1e4), n.at(2).asNumber(-1e4, 1e4)};
}

// A shot's subject, speaker and addressee name agents of the scene it is rendered in.
void checkAgents(const JsonNode& n, const Shot& s, const scene::Scene& scene) {
  for (const auto& [key, name] : {std::pair<const char*, const std::string*>{"subject", &s.subject},
                                  {"speaker", &s.speaker}, {"addressee", &s.addressee}})
    if (!name->empty() && !scene.findAgent(*name))
      n[key].fail("expected an agent of scene '" + scene.name + "', found '" + *name + "'");
}

Shot parseShot(const JsonNode& n, int64_t frameCount) {
  n.allowOnly({"first", "last", "kind", "subject", "speaker", "addressee", "position", "target", "fov", "reason"});
  Shot s;
  s.first = n["first"].asInt(0, frameCount - 1);
  s.last = n["last"].asInt(s.first, frameCount - 1);
  std::vector<std::string> kinds = scene::kShotKinds;
  kinds.push_back("fixed");
  s.kind = n["kind"].asEnum(kinds);
  s.subject = n.get("subject", std::string());
  s.speaker = n.get("speaker", std::string());
  s.addressee = n.get("addressee", std::string());
  s.position = parsePoint(n["position"]);
  s.target = parsePoint(n["target"]);
  if (s.position == s.target) n["target"].fail("expected a target apart from the camera's position");
  s.fovDegrees = n["fov"].asNumber(1, 170);
  s.reason = n.get("reason", std::string());
  return s;
}

ShotList parse(const JsonDocument& doc, const scene::Scene* scene) {
  const JsonNode root = doc.root();
  if (!root.isObject()) root.fail("expected a shot list object");
  root.allowOnly({"scene", "animation", "direction", "fps", "frameCount", "aspect", "shots"});
  ShotList list;
  list.scene = root.get("scene", std::string());
  list.animation = root.get("animation", std::string());
  list.direction = root["direction"].asEnum({"auto", "fixed"});
  list.fps = root["fps"].asNumber(1, 120);
  list.frameCount = root["frameCount"].asInt(1, INT64_MAX);
  list.aspect = root["aspect"].asNumber(0.1, 10);
  const JsonNode shots = root["shots"];
  if (!shots.isArray() || shots.size() == 0) shots.fail("expected a non-empty array of shots");
  int64_t next = 0;
  for (const JsonNode& n : shots.items()) {
    Shot s = parseShot(n, list.frameCount);
    if (scene) checkAgents(n, s, *scene);
    if (s.first != next)
      n["first"].fail(fmt::format("expected frame {}: shots follow one another without gap or overlap", next));
    next = s.last + 1;
    list.shots.push_back(std::move(s));
  }
  if (next != list.frameCount)
    shots.fail(fmt::format("the shots end at frame {}; expected them to cover frames 0 to {}", next - 1,
                           list.frameCount - 1));
  return list;
}

}  // namespace

size_t ShotList::indexAt(int64_t frame) const {
  // The last shot whose first frame is at or before `frame`.
  auto it = std::upper_bound(shots.begin(), shots.end(), frame,
                             [](int64_t f, const Shot& s) { return f < s.first; });
  return it == shots.begin() ? 0 : static_cast<size_t>(it - shots.begin()) - 1;
}

const Shot& ShotList::at(int64_t frame) const { return shots.at(indexAt(frame)); }

void writeShots(const std::filesystem::path& path, const ShotList& list) {
  Json shots = Json::array();
  for (const Shot& s : list.shots) {
    Json j = {{"first", s.first}, {"last", s.last}, {"kind", s.kind}};
    if (!s.subject.empty()) j["subject"] = s.subject;
    if (!s.speaker.empty()) j["speaker"] = s.speaker;
    if (!s.addressee.empty()) j["addressee"] = s.addressee;
    j["position"] = pointJson(s.position);
    j["target"] = pointJson(s.target);
    j["fov"] = s.fovDegrees;
    if (!s.reason.empty()) j["reason"] = s.reason;
    shots.push_back(std::move(j));
  }
  const Json doc = {{"scene", list.scene},   {"animation", list.animation}, {"direction", list.direction},
                    {"fps", list.fps},       {"frameCount", list.frameCount}, {"aspect", list.aspect},
                    {"shots", std::move(shots)}};
  writeJsonAtomic(path, doc);
}

ShotList readShots(const std::filesystem::path& path, const scene::Scene* scene) {
  if (!std::filesystem::exists(path))
    throw InputError(path.string() + ": no such file; run 'animconv direct' first");
  return parse(*JsonDocument::parseFile(path), scene);
}

ShotList parseShotsText(std::string text, std::string fileName) {
  return parse(*JsonDocument::parseText(std::move(text), std::move(fileName)), nullptr);
}

}  // namespace animconv::direction
