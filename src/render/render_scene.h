#pragma once
// The Embree scene of one animation: every rigid segment's mesh is built once as its own
// Embree scene and placed by an instance (RTC_GEOMETRY_TYPE_INSTANCE) in a dynamic top-level
// scene; a frame only sets the instances' transforms, refits the morphing face meshes
// (RTC_BUILD_QUALITY_REFIT) and commits. Nothing is rebuilt from scratch per frame.
#include <embree3/rtcore.h>

#include <functional>
#include <memory>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/animation_clip.h"
#include "render/box.h"
#include "render/mesh.h"

namespace animconv::render {

// What a ray hit, in world space.
struct SurfaceHit {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0, 1, 0};      // smooth, interpolated from the vertex normals
  glm::vec3 geometric{0, 1, 0};   // the triangle's own normal
  glm::vec3 uvw{0.0f};
  const Material* material = nullptr;
  bool figure = false;            // part of a figure (not the set)
};

// Makes the interpolated normal n and the triangle's normal g unit; a degenerate g becomes
// +y, a degenerate n becomes g. Branch-free, so a loop over hits vectorizes.
inline void unitNormals(glm::vec3& n, glm::vec3& g) {
  const float ln = glm::length(n), lg = glm::length(g);
  const glm::vec3 gu = g / lg, nu = n / ln;
  g = {lg > 0 ? gu.x : 0.0f, lg > 0 ? gu.y : 1.0f, lg > 0 ? gu.z : 0.0f};
  n = {ln > 0 ? nu.x : g.x, ln > 0 ? nu.y : g.y, ln > 0 ? nu.z : g.z};
}

class RenderScene {
 public:
  RenderScene(const AnimationClip& clip, std::vector<Mesh> setMeshes);
  ~RenderScene();
  RenderScene(const RenderScene&) = delete;
  RenderScene& operator=(const RenderScene&) = delete;

  // Moves the instances and refits the face meshes to `pose`, then commits the top level.
  void update(const FramePose& pose);

  RTCScene scene() const { return top_; }
  // The same instances split in two: the figures alone (moving every frame) and the set alone
  // (still for the whole clip), for the set layer (render/set_layer.h).
  RTCScene figureScene() const { return figures_; }
  RTCScene setScene() const { return set_; }
  RTCDevice device() const { return device_; }
  // World bounds of each figure (the meshes under one root node) at the last update.
  const std::vector<Box>& figureBoxes() const { return figureBoxes_; }
  // World bounds of each figure instance (a limb segment, the head...) at the last update:
  // much tighter than its figure's box, for the set layer's film mask.
  const std::vector<Box>& figurePartBoxes() const { return partBoxes_; }
  // What a film ray hit, its normals unit.
  SurfaceHit surface(const RTCRayHit& hit) const;
  // The same with its normals as they leave the instance's transform, not yet unit: the
  // tile's SIMD loops make them unit (render/tile_lanes.h), as unitNormals() does here.
  SurfaceHit surfaceBeforeUnit(const RTCRayHit& hit) const;

  // Each figure's world box at `pose`, as update(pose) would make figureBoxes(), without
  // touching the scene: the set layer asks where the figures will be in every frame.
  std::vector<Box> figureBoxesAt(const FramePose& pose) const;
  // Where each figure goes in frames first..last of the clip: the union of its boxes.
  std::vector<Box> figureSpace(const AnimationClip& clip, int64_t first, int64_t last) const;

  // World bounds of the figures (all animated meshes) at `pose`: the camera frames them.
  void figureBounds(const FramePose& pose, glm::vec3& lo, glm::vec3& hi) const;

  // Each mesh as the last update placed it: its material, and its vertices and smooth normals
  // in world space (render/scene_export.h writes a frame for another renderer with it).
  void forEachWorldMesh(const std::function<void(const Mesh& mesh, const std::vector<glm::vec3>& positions,
                                                 const std::vector<glm::vec3>& normals, bool figure)>& visit) const;
  size_t instanceCount() const { return instances_.size(); }
  size_t morphMeshCount() const;

 private:
  struct Object {
    RTCScene scene = nullptr;
    std::vector<Mesh> meshes;                     // one per Embree geometry (geomID order)
    std::vector<RTCGeometry> geometries;
    bool morphing = false;
    std::vector<std::vector<glm::vec3>> current;  // morphed positions (morphing objects)
    std::vector<std::vector<glm::vec3>> currentNormals;
    Box bounds;                                   // of the rest shape, in the object's frame
    // Per mesh, the weights of the targets that move it as `current` was blended with
    // (zero for the others); empty before the first blend.
    std::vector<std::vector<float>> shownWeights;
  };
  struct Instance {
    int object = -1;
    int node = -1;                                // -1: the set, at the origin
    RTCGeometry geometry = nullptr;
    glm::mat4 toWorld{1.0f};
    glm::mat3 normalToWorld{1.0f};
    int figure = -1;                              // index into figureBoxes_; -1: the set
  };

  int addObject(std::vector<Mesh> meshes, bool morphing);
  void addInstance(int object, int node);
  void morph(Object& object, const std::vector<float>& weights);
  void blend(Object& object, size_t mesh, const std::vector<float>& weights);
  void extendWorldBox(Box& box, const Instance& inst, const glm::mat4& toWorld) const;
  // Each figure instance's world box at `pose`, and each figure's box around its parts.
  void boxesAt(const FramePose& pose, std::vector<Box>& parts, std::vector<Box>& figures) const;

  RTCDevice device_ = nullptr;
  RTCScene top_ = nullptr, figures_ = nullptr, set_ = nullptr;
  std::vector<Object> objects_;
  std::vector<Instance> instances_;               // index = geomID in the top-level scene
  std::vector<Box> figureBoxes_;
  std::vector<Box> partBoxes_;
};

}  // namespace animconv::render
