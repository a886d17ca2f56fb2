#include "render/frame_key.h"

#include <fmt/core.h>
#include <tbb/parallel_for.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "render/render_animation.h"

namespace animconv::render {

namespace {

constexpr const char* kAnimationKey = "animconv:hash";
constexpr const char* kSettingsKey = "animconv:settings";

// A section of the scene file as written (null when absent): its parsed JSON, whose dump
// is canonical (sorted keys, one spelling per number).
Json sceneSection(const scene::Scene& scene, const char* name) {
  if (!scene.document || !scene.document->json().contains(name)) return nullptr;
  return scene.document->json().at(name);
}

}  // namespace

std::string renderSettingsKey(const scene::Scene& scene, const FrameSettings& settings) {
  Json render = sceneSection(scene, "render");
  if (render.is_object()) render.erase("crf");
  Json places = Json::array();
  for (const auto& a : scene.agents) places.push_back(a.position);
  const Json key = {{"renderer", kRendererVersion}, {"stage", sceneSection(scene, "stage")},
                    {"render", render},             {"agents", places},
                    {"seed", scene.seed},           {"frame", settings}};
  return fmt::format("{}x{} spp{} {:016x}", settings.width, settings.height, settings.spp, hashName(key.dump()));
}

FrameSettings frameSettingsFor(const scene::Scene& scene, int width, int height, int spp) {
  FrameSettings s;
  s.width = width;
  s.height = height;
  s.useSamplesPerPixel(spp);
  s.seed = scene.seed;
  return s;
}

ImageMetadata FrameKey::metadata() const {
  return {{kAnimationKey, animation}, {kSettingsKey, settings}, {"Software", kRendererVersion}};
}

FrameKey frameKeyFor(const std::string& animationHash, const scene::Scene& scene, const FrameSettings& settings) {
  return {animationHash, renderSettingsKey(scene, settings)};
}

FrameKey frameKeyFor(const std::string& animationHash, const scene::Scene& scene, int width, int height, int spp) {
  return frameKeyFor(animationHash, scene, frameSettingsFor(scene, width, height, spp));
}

// The settings key with a shot's camera (its pose and field of view, on this film's aspect).
static std::string withCamera(const std::string& settingsKey, const direction::Shot& shot, float aspect) {
  const Json camera = {{"position", shot.position}, {"target", shot.target}, {"fov", shot.fovDegrees}, {"aspect", aspect}};
  return fmt::format("{} camera {:016x}", settingsKey, hashName(camera.dump()));
}

FrameKeys::FrameKeys(std::string animationHash, const scene::Scene& scene, const FrameSettings& settings,
                     direction::ShotList shots)
    : animation_(std::move(animationHash)), shots_(std::move(shots)) {
  const std::string base = renderSettingsKey(scene, settings);
  const float aspect = static_cast<float>(settings.width) / static_cast<float>(settings.height);
  for (const auto& shot : shots_.shots) settings_.push_back(withCamera(base, shot, aspect));
}

FrameKeys::FrameKeys(std::string animationHash, const scene::Scene& scene, int width, int height, int spp,
                     direction::ShotList shots)
    : FrameKeys(std::move(animationHash), scene, frameSettingsFor(scene, width, height, spp), std::move(shots)) {
}

FrameKey FrameKeys::at(int64_t frame) const { return {animation_, settings_[shots_.indexAt(frame)]}; }

std::string FrameKeys::clipKey() const {
  std::string shots;
  for (size_t i = 0; i < settings_.size(); ++i)
    shots += fmt::format("{}:{} {}\n", shots_.shots[i].first, shots_.shots[i].last, settings_[i]);
  return fmt::format("{} shots {:016x}", animation_, hashName(shots));
}

FrameKey readFrameKey(const std::filesystem::path& frame) {
  const ImageMetadata m = readImageMetadata(frame);
  FrameKey key;
  if (auto a = m.find(kAnimationKey); a != m.end()) key.animation = a->second;
  if (auto s = m.find(kSettingsKey); s != m.end()) key.settings = s->second;
  return key;
}

std::string frameMismatch(const std::filesystem::path& path, const FrameKey& expected) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return "missing";
  const FrameKey key = readFrameKey(path);
  if (key == expected) return {};
  if (key.animation.empty() && key.settings.empty()) return "carries no frame key (not a frame animconv rendered, or unreadable)";
  if (key.animation != expected.animation)
    return fmt::format("shows another animation (hash {}, animation.glb has {})", key.animation, expected.animation);
  return fmt::format("was rendered with other settings ({}, expected {})", key.settings, expected.settings);
}

void requireFrames(const std::filesystem::path& framesDir, int64_t first, int64_t last, const FrameKeys& expected) {
  // Each frame's key is read on its own (a file open and its metadata): in parallel, and the
  // first frame in order that fails is the one named, whatever the threads did.
  std::vector<std::string> why(static_cast<size_t>(last - first + 1));
  tbb::parallel_for(first, last + 1, [&](int64_t f) {
    why[static_cast<size_t>(f - first)] = frameMismatch(framePath(framesDir, f), expected.at(f));
  });
  for (int64_t f = first; f <= last; ++f)
    if (const std::string& w = why[static_cast<size_t>(f - first)]; !w.empty())
      throw InputError(fmt::format("{}: {} (frames {}:{} must all be this animation's, rendered at {})",
                                   framePath(framesDir, f).string(), w, first, last, expected.at(f).settings));
}

}  // namespace animconv::render
