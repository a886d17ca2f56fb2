#include "motion/animate.h"

#include <memory>

#include "core/error.h"
#include "core/model_files.h"
#include "core/progress.h"
#include "core/rng.h"
#include "core/time.h"
#include "figure/figure_model.h"
#include "motion/animation_glb.h"

namespace animconv::motion {

namespace {

struct AgentParts {
  figure::FigureModel figure;
  Skeleton skeleton;
  Placement placement;
};

// Whom an agent's eyes rest on before its first gaze shift: in a dyad the other agent; in a
// group the agent its earliest shift toward someone names (score.json `at`), or else the next
// agent in the scene's order.
size_t firstLookedAt(const scene::Scene& scene, const behavior::AgentScore& score, size_t self) {
  const size_t n = scene.agents.size();
  if (n == 2) return 1 - self;
  const behavior::GazeShift* first = nullptr;
  for (const auto& g : score.gaze)
    if (!g.at.empty() && (first == nullptr || g.start < first->start)) first = &g;
  if (first != nullptr)
    for (size_t j = 0; j < n; ++j)
      if (j != self && scene.agents[j].name == first->at) return j;
  return (self + 1) % n;
}

}  // namespace

std::vector<figure::FigureModel> loadFigures(const scene::Scene& scene) {
  std::vector<figure::FigureModel> figures;
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    const std::string& model = scene.agents[i].figure.model;
    std::filesystem::path file;
    try {
      file = findModelFile(scene.file, model + ".glb");
    } catch (const InputError& e) {
      scene.fail("/agents/" + std::to_string(i) + "/figure/model", "no figure model '" + model + "': " + e.what());
    }
    figures.push_back(figure::loadFigureModel(file));
  }
  return figures;
}

void checkInputs(const scene::Scene& scene) {
  HandshapeLibrary::load(findModelFile(scene.file, "handshapes.json"));
  loadMotionLimits(findModelFile(scene.file, "motion-limits.json"));
  jawDegreesFromVisemes(findModelFile(scene.file, "visemes.json"));
}

std::vector<std::string> handshapeNames(const scene::Scene& scene) {
  return HandshapeLibrary::load(findModelFile(scene.file, "handshapes.json")).names();
}

AnimateResult animate(const scene::Scene& scene, const behavior::Score& score, const AnimateOptions& options) {
  if (!(score.duration > 0)) throw InputError("score.json: duration must be positive, found " + std::to_string(score.duration));
  const double fps = scene.render.fps;
  const int64_t frames = frameCount(score.duration, fps);

  const HandshapeLibrary handshapes = HandshapeLibrary::load(findModelFile(scene.file, "handshapes.json"));
  const auto limitsFile = findModelFile(scene.file, "motion-limits.json");
  const MotionLimits limits = loadMotionLimits(limitsFile);
  const behavior::GestureSpace gestureSpace = behavior::loadGestureSpace(limitsFile);
  const auto visemeJaw = jawDegreesFromVisemes(findModelFile(scene.file, "visemes.json"));

  std::vector<figure::FigureModel> figures = loadFigures(scene);
  std::vector<std::unique_ptr<AgentParts>> parts;
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    const auto& a = scene.agents[i];
    auto p = std::make_unique<AgentParts>();
    p->figure = std::move(figures[i]);
    p->skeleton = p->figure.skeleton();
    p->placement.position = Vec3(a.position[0], a.position[1], a.position[2]);
    const auto facing = scene.facingPoint(a.name);
    // Facing the group's centre (for two agents, the other agent) unless the scene says otherwise.
    p->placement.yawDegrees = a.facingDegrees ? *a.facingDegrees
                                              : facingYawDegrees(p->placement.position, Vec3(facing[0], facing[1], facing[2]));
    parts.push_back(std::move(p));
  }

  std::vector<AgentTrack> tracks;
  std::vector<std::unique_ptr<AgentMotion>> motions;
  for (size_t i = 0; i < scene.agents.size(); ++i) {
    const auto& a = scene.agents[i];
    const AgentParts& self = *parts[i];
    AgentSetup setup;
    setup.skeleton = &self.skeleton;
    setup.score = &score.agent(a.name);
    const AgentParts& other = *parts[firstLookedAt(scene, *setup.score, i)];
    setup.handshapes = &handshapes;
    setup.jawDegrees = self.figure.jawOpeningDegrees.empty() ? visemeJaw : self.figure.jawOpeningDegrees;
    setup.limits = limits;
    setup.placement = self.placement;
    setup.gestureSpace = gestureSpace;
    setup.gestureScale = a.gestureSpace;
    setup.otherEyes = other.placement.toWorld(eyeCentre(other.skeleton));
    setup.breathingPhase = Rng(scene.seed, "motion/breathing/" + a.name).uniform();
    motions.push_back(std::make_unique<AgentMotion>(std::move(setup)));

    AgentTrack track;
    track.name = a.name;
    track.figure = &self.figure;
    track.placement = self.placement;
    for (const auto& [k, c] : a.figure.colors) track.colors[k] = c;
    tracks.push_back(std::move(track));
  }

  ProgressReporter progress("animate", frames * static_cast<int64_t>(motions.size()), options.quiet);
  for (size_t i = 0; i < motions.size(); ++i) {
    tracks[i].frames.reserve(static_cast<size_t>(frames));
    for (int64_t f = 0; f < frames; ++f) {
      tracks[i].frames.push_back(motions[i]->at(frameTime(f, fps)));
      progress.update();
    }
  }
  progress.done();

  AnimationInfo info;
  info.fps = fps;
  info.frameCount = frames;
  info.duration = score.duration;
  info.scene = scene.name;
  AnimateResult r;
  r.glb = buildAnimationGlb(tracks, info);
  r.frameCount = frames;
  r.fps = fps;
  r.hash = animationHash(r.glb);
  return r;
}

}  // namespace animconv::motion
