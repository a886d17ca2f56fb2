#include "direction/direct.h"

#include <map>

#include <fmt/core.h>

#include "core/time.h"
#include "direction/cues.h"
#include "direction/cut_points.h"
#include "direction/framing.h"
#include "direction/idiom_net.h"

namespace animconv::direction {

namespace {

Point point(glm::vec3 v) { return {v.x, v.y, v.z}; }

glm::vec3 vec(const scene::Vec3& v) {
  return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

// A fixed camera must see the figures, not stand inside one.
void checkOutsideFigures(const scene::Scene& scene, const FigureTrack& track) {
  const glm::vec3 eye = vec(scene.stage.camera.position);
  for (size_t a = 0; a < track.agents.size(); ++a)
    for (int64_t f = 0; f < track.frameCount; ++f)
      if (track.at(a, f).body.contains(eye)) {
        const std::string pointer = "/stage/camera/position";
        const FileLoc loc = scene.document ? scene.document->locate(pointer) : FileLoc{scene.file.string()};
        throw Error(loc, "stage.camera.position",
                    fmt::format("the camera at [{:g}, {:g}, {:g}] is inside {}'s figure at frame {}; expected a "
                                "place outside the figures",
                                eye.x, eye.y, eye.z, track.agents[a], f));
      }
}

Shot fixedShot(const scene::Scene& scene, const FigureTrack& track, double aspect) {
  Shot s;
  s.first = 0;
  s.last = track.frameCount - 1;
  s.kind = "fixed";
  const auto& c = scene.stage.camera;
  if (c.isDefault || c.automatic()) {
    // The figures' top at the first frame sets the two-shot's top edge.
    float top = 0;
    for (size_t a = 0; a < track.agents.size(); ++a) top = std::max(top, track.at(a, 0).body.hi.y);
    const CameraPose pose = defaultTwoShot(scene, top > 0 ? top : 1.8f, static_cast<float>(aspect));
    s.position = point(pose.position), s.target = point(pose.target), s.fovDegrees = pose.fovDegrees;
    s.reason = "the default two-shot";
  } else {
    checkOutsideFigures(scene, track);
    s.position = c.position, s.target = c.target, s.fovDegrees = c.fovDegrees;
    s.reason = "the scene's camera";
  }
  return s;
}

// Whether each agent gestures at each frame: from a performed gesture's start to its end.
Gesturing gesturingFrames(const behavior::Score& score, const FigureTrack& track) {
  Gesturing g(track.agents.size(), std::vector<bool>(static_cast<size_t>(track.frameCount), false));
  for (const auto& a : score.agents) {
    const size_t agent = track.agentIndex(a.agent);
    for (const auto& gesture : a.gestures) {
      if (gesture.aborted) continue;
      const int64_t f0 = std::max<int64_t>(0, frameAt(gesture.phases.start, track.fps));
      const int64_t f1 = std::min<int64_t>(track.frameCount - 1, frameAt(gesture.phases.end, track.fps) + 1);
      for (int64_t f = f0; f <= f1; ++f) g[agent][static_cast<size_t>(f)] = true;
    }
  }
  return g;
}

}  // namespace

std::vector<std::vector<size_t>> cameraSetups(const std::vector<Shot>& shots) {
  std::vector<std::vector<size_t>> setups;
  std::map<std::string, size_t> byKey;
  for (size_t i = 0; i < shots.size(); ++i) {
    const Shot& s = shots[i];
    // The establishing shot's camera depends on the group alone; the others on whom they film
    // and from whose side.
    const std::string key = s.subject.empty() ? s.kind : s.kind + "\n" + s.subject + "\n" + s.speaker + "\n" + s.addressee;
    const auto [it, added] = byKey.emplace(key, setups.size());
    if (added) setups.emplace_back();
    setups[it->second].push_back(i);
  }
  return setups;
}

double filmAspect(const scene::Scene& scene) {
  return static_cast<double>(scene.render.width) / static_cast<double>(scene.render.height);
}

ShotList fixedShots(const scene::Scene& scene, const FigureTrack& track) {
  ShotList list;
  list.scene = scene.name;
  list.animation = track.hash;
  list.fps = track.fps;
  list.frameCount = track.frameCount;
  list.aspect = filmAspect(scene);
  list.direction = "fixed";
  list.shots.push_back(fixedShot(scene, track, list.aspect));
  return list;
}

ShotList direct(const scene::Scene& scene, const speech::Timeline& timeline, const behavior::Score& score,
                const FigureTrack& track) {
  for (const auto& agent : scene.agents) track.agentIndex(agent.name);  // every agent has a figure
  const auto& camera = scene.stage.camera;
  if (!camera.automatic()) return fixedShots(scene, track);
  for (const auto& agent : scene.agents) {
    const FigureFrame& f = track.at(track.agentIndex(agent.name), 0);
    if (f.head.empty() || f.leftHand.empty() || f.rightHand.empty())
      throw InputError("animation.glb: figure '" + agent.name +
                       "' has no skullbase or radiocarpal segments to frame; run 'animconv animate' again");
  }
  ShotList list = fixedShots(scene, track);
  list.shots.clear();
  list.direction = "auto";
  const std::vector<CutPoint> cuts = cutPoints(timeline, track.fps, track.frameCount);
  const Cues cues(timeline, score);
  IdiomInputs in;
  in.cuts = &cuts;
  in.cues = &cues;
  in.camera = &camera;
  in.fps = track.fps;
  in.frameCount = track.frameCount;
  const std::vector<PlannedShot> planned = planShots(in, scene.seed);
  const Gesturing gesturing = gesturingFrames(score, track);
  for (size_t i = 0; i < planned.size(); ++i) {
    const PlannedShot& p = planned[i];
    Shot s;
    s.first = p.first;
    s.last = i + 1 < planned.size() ? planned[i + 1].first - 1 : track.frameCount - 1;
    s.kind = p.kind;
    s.subject = p.subject;
    s.speaker = p.speaker;
    s.addressee = p.addressee;
    s.reason = p.reason;
    list.shots.push_back(std::move(s));
  }
  // One camera per setup, framed over the frames of all its shots (cameraSetups).
  for (const std::vector<size_t>& setup : cameraSetups(list.shots)) {
    std::vector<FrameSpan> spans;
    for (size_t i : setup) spans.push_back({list.shots[i].first, list.shots[i].last});
    const CameraPose pose = frameShot(planned[setup.front()], spans, scene, track, gesturing, static_cast<float>(list.aspect));
    for (size_t i : setup) {
      Shot& s = list.shots[i];
      s.position = point(pose.position), s.target = point(pose.target), s.fovDegrees = pose.fovDegrees;
    }
  }
  return list;
}

}  // namespace animconv::direction
