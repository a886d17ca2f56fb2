#pragma once
// A small animation.glb built in the test with tinygltf, in the layout of the team's
// contract: two top nodes named by the agents, rigid segments (boxes) on joint nodes, a head
// with morph targets, rotation, translation and weights channels keyed at every frame.
#include <filesystem>
#include <string>

namespace animconv::test {

struct SyntheticClipOptions {
  int frames = 6;
  double fps = 30;
  std::string hash = "synthetic-0001";
  double armSwingDegrees = 60;   // how far the right arm turns over the clip
};

void writeSyntheticClip(const std::filesystem::path& glb, const SyntheticClipOptions& options = {});

}  // namespace animconv::test
