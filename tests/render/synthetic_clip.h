#pragma once
// A small animation.glb built in the test with tinygltf, in the layout of docs/motion.md:
// two top nodes named by the agents, rigid segments (boxes) on joint nodes, a head with
// morph targets, rotation, translation and weights channels keyed at every frame.
#include <filesystem>
#include <string>

#include "direction/shots.h"
#include "render/animation_clip.h"
#include "render/camera.h"
#include "render/render_scene.h"
#include "scene/scene.h"

namespace animconv::test {

struct SyntheticClipOptions {
  int frames = 6;
  double fps = 30;
  std::string hash = "synthetic-0001";
  double armSwingDegrees = 60;   // how far the right arm turns over the clip
  double georgeStepMetres = 0;   // how far George steps toward the camera over the clip
};

// Writes the clip and, beside it, shots.json with the still two-shot of the bank scene.
void writeSyntheticClip(const std::filesystem::path& glb, const SyntheticClipOptions& options = {});

// The bank scene with the synthetic clip written to a scratch folder of this name, loaded,
// and placed with the set in an Embree scene (its pose not yet set: call world.update).
struct SyntheticWorld {
  explicit SyntheticWorld(const std::string& scratchName);
  std::filesystem::path dir;      // the scratch folder holding animation.glb and shots.json
  scene::Scene scene;
  render::AnimationClip clip;
  render::RenderScene world;
  direction::ShotList shots;      // the still two-shot written beside the clip
  render::CameraRig camera(float aspect) const;
};

}  // namespace animconv::test
