#pragma once
// animation.glb as the renderer sees it (its layout: docs/motion.md): the node tree of
// both figures, their meshes (rigid segments and the morphing faces), and the animation
// "conversation" sampled per frame. Read with tinygltf, independent of the stages that wrote it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "render/mesh.h"

namespace tinygltf {
class Model;
}

namespace animconv::render {

struct ClipNode {
  std::string name;                 // "Gilbert/r_elbow"
  int parent = -1;
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  bool hasMatrix = false;
  glm::mat4 matrix{1.0f};           // when the node gives a matrix instead of TRS
  int mesh = -1;                    // index into AnimationClip::meshes
  std::vector<float> weights;       // the node's default morph weights
};

// One glTF mesh: its primitives, each a renderer mesh with its own material.
struct ClipMesh {
  std::string name;
  std::vector<Mesh> primitives;
  size_t targetCount = 0;           // morph targets (the same for every primitive)
  std::vector<float> weights;       // the mesh's default weights
};

// A channel of the animation, resampled at the clip's frames: value i is frame i.
struct FrameChannel {
  enum class Path { Translation, Rotation, Scale, Weights };
  int node = -1;
  Path path = Path::Rotation;
  size_t width = 0;                 // 3, 4 or the node's target count
  std::vector<float> perFrame;      // frameCount * width
};

// Where every node of animation.glb is at one frame, and every node's current morph weights:
// the file's sampled transforms, not a kinematic pose (that is figure/kinematics.h's Pose,
// which animate turned into these).
struct FramePose {
  std::vector<glm::mat4> world;                 // node to world
  std::vector<std::vector<float>> weights;      // per node (empty: no morph targets)
};

class AnimationClip {
 public:
  static AnimationClip load(const std::filesystem::path& glb);
  // The same from a glTF binary's bytes (`sourceName` names it in errors).
  static AnimationClip fromBytes(const std::string& bytes, const std::string& sourceName);
  static AnimationClip fromModel(const tinygltf::Model& model, const std::string& sourceName,
                                 const std::string& fallbackHash);
  // The `hash` load() would give, read from the binary's JSON chunk alone (the mux asks only
  // which animation the frames show; parsing the whole clip took it 0.3 s). A file whose
  // JSON chunk names no hash, or cannot be read, is loaded in full: the same hash, or
  // load()'s error.
  static std::string hashOf(const std::filesystem::path& glb);

  FramePose pose(int64_t frame) const;  // frames outside [0, frameCount) clamp to the ends

  std::vector<ClipNode> nodes;
  std::vector<int> order;           // parents before children
  std::vector<ClipMesh> meshes;
  std::vector<FrameChannel> channels;
  double fps = 30;
  int64_t frameCount = 1;
  std::string sceneName;            // asset.extras.scene
  std::string hash;                 // asset.extras.hash: which animation a frame shows
};

}  // namespace animconv::render
