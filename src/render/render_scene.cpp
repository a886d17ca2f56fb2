#include "render/render_scene.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/error.h"

namespace animconv::render {

namespace {

// Embree reports errors through a callback that must not throw; the message is kept and
// thrown after the call that caused it (checkDevice).
std::mutex gEmbreeErrorMutex;
std::string gEmbreeError;
void onEmbreeError(void*, RTCError code, const char* message) {
  std::lock_guard<std::mutex> lock(gEmbreeErrorMutex);
  if (code != RTC_ERROR_NONE && gEmbreeError.empty()) gEmbreeError = message ? message : "unknown error";
}

void checkDevice() {
  std::lock_guard<std::mutex> lock(gEmbreeErrorMutex);
  if (gEmbreeError.empty()) return;
  std::string message = "Embree: " + gEmbreeError;
  gEmbreeError.clear();
  throw Error(message);
}

void fillVertices(RTCGeometry g, const std::vector<glm::vec3>& p, bool create) {
  float* v = create ? static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                                  3 * sizeof(float), p.size()))
                    : static_cast<float*>(rtcGetGeometryBufferData(g, RTC_BUFFER_TYPE_VERTEX, 0));
  std::memcpy(v, p.data(), p.size() * sizeof(glm::vec3));
}

}  // namespace

RenderScene::RenderScene(const AnimationClip& clip, std::vector<Mesh> setMeshes) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw Error("Embree: cannot create a device");
  rtcSetDeviceErrorFunction(device_, onEmbreeError, nullptr);
  for (RTCScene* s : {&top_, &figures_, &set_}) {
    *s = rtcNewScene(device_);
    rtcSetSceneFlags(*s, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(*s, RTC_BUILD_QUALITY_LOW);
  }

  // A rigid mesh is shared by every node that shows it; a morphing mesh gets an object per
  // node, since each node carries its own weights.
  std::map<int, int> rigidObjectOfMesh;
  for (int node : clip.order) {
    const ClipNode& n = clip.nodes[static_cast<size_t>(node)];
    if (n.mesh < 0) continue;
    const ClipMesh& m = clip.meshes[static_cast<size_t>(n.mesh)];
    if (m.primitives.empty()) continue;
    if (m.targetCount > 0) {
      addInstance(addObject(m.primitives, true), node);
    } else {
      auto it = rigidObjectOfMesh.find(n.mesh);
      if (it == rigidObjectOfMesh.end()) it = rigidObjectOfMesh.emplace(n.mesh, addObject(m.primitives, false)).first;
      addInstance(it->second, node);
    }
  }
  if (!setMeshes.empty()) addInstance(addObject(std::move(setMeshes), false), -1);
  // A figure is everything under one root node of the clip.
  std::map<int, int> figureOfRoot;
  for (auto& inst : instances_) {
    if (inst.node < 0) continue;
    int root = inst.node;
    while (clip.nodes[static_cast<size_t>(root)].parent >= 0) root = clip.nodes[static_cast<size_t>(root)].parent;
    inst.figure = figureOfRoot.emplace(root, static_cast<int>(figureOfRoot.size())).first->second;
  }
  figureBoxes_.resize(figureOfRoot.size());
  update(clip.pose(0));
  rtcCommitScene(set_);
  checkDevice();
}

RenderScene::~RenderScene() {
  for (auto& o : objects_) rtcReleaseScene(o.scene);
  for (RTCScene s : {top_, figures_, set_})
    if (s) rtcReleaseScene(s);
  if (device_) rtcReleaseDevice(device_);
}

int RenderScene::addObject(std::vector<Mesh> meshes, bool morphing) {
  for (auto& mesh : meshes) addNormalDeltas(mesh);
  // A target moves a few vertices (the brows, the lips): a frame visits only those.
  for (auto& mesh : meshes)
    for (auto& target : mesh.targets) {
      target.moved.clear();
      const size_t n = std::max(target.positionDeltas.size(), target.normalDeltas.size());
      for (size_t i = 0; i < n; ++i) {
        const bool moves = i < target.positionDeltas.size() && target.positionDeltas[i] != glm::vec3(0.0f);
        const bool turns = i < target.normalDeltas.size() && target.normalDeltas[i] != glm::vec3(0.0f);
        if (moves || turns) target.moved.push_back(static_cast<uint32_t>(i));
      }
    }
  Object o;
  o.scene = rtcNewScene(device_);
  o.morphing = morphing;
  if (morphing) rtcSetSceneFlags(o.scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(o.scene, morphing ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH);
  for (auto& mesh : meshes) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (morphing) rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_REFIT);
    fillVertices(g, mesh.positions, true);
    auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                3 * sizeof(uint32_t), mesh.indices.size() / 3));
    std::memcpy(idx, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    rtcCommitGeometry(g);
    rtcAttachGeometry(o.scene, g);
    rtcReleaseGeometry(g);  // the scene keeps its reference
    o.geometries.push_back(g);
    if (morphing) {
      o.current.push_back(mesh.positions);
      o.currentNormals.push_back(mesh.normals);
      o.shownWeights.emplace_back();
    }
  }
  // A morphing mesh stays within its rest bounds padded by the sum of its targets' largest
  // moves (weights are at most 1), so the bounds hold for every frame.
  for (const auto& mesh : meshes) {
    glm::vec3 pad(0.0f);
    for (const auto& t : mesh.targets) {
      glm::vec3 most(0.0f);
      for (const auto& d : t.positionDeltas) most = glm::max(most, glm::abs(d));
      pad += most;
    }
    for (const auto& p : mesh.positions) o.bounds.extend(p - pad), o.bounds.extend(p + pad);
  }
  o.meshes = std::move(meshes);
  rtcCommitScene(o.scene);
  objects_.push_back(std::move(o));
  return static_cast<int>(objects_.size() - 1);
}

void RenderScene::addInstance(int object, int node) {
  Instance inst;
  inst.object = object;
  inst.node = node;
  inst.geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(inst.geometry, objects_[static_cast<size_t>(object)].scene);
  rtcSetGeometryTransform(inst.geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &inst.toWorld[0][0]);
  rtcCommitGeometry(inst.geometry);
  const unsigned id = rtcAttachGeometry(top_, inst.geometry);
  if (id != instances_.size()) throw Error("Embree: unexpected instance id");
  rtcAttachGeometryByID(node >= 0 ? figures_ : set_, inst.geometry, id);  // same id: surface() serves both
  rtcReleaseGeometry(inst.geometry);  // the scene keeps its reference
  instances_.push_back(inst);
}

size_t RenderScene::morphMeshCount() const {
  size_t n = 0;
  for (const auto& o : objects_) n += o.morphing ? 1 : 0;
  return n;
}

// Blends the morph targets on the CPU (glTF 2.0 §3.7.2.2: base + sum of weight * delta).
// A mesh is blended from the weights of the targets that move it alone: the head's meshes
// that no target moves (a third of its triangles) keep their rest shape and are not refitted,
// and a mesh whose own weights did not change since the last frame keeps its blend.
void RenderScene::morph(Object& o, const std::vector<float>& weights) {
  bool refit = false;
  for (size_t g = 0; g < o.meshes.size(); ++g) {
    const Mesh& mesh = o.meshes[g];
    std::vector<float>& shown = o.shownWeights[g];
    bool moves = false, changed = shown.empty();
    if (changed) shown.assign(mesh.targets.size(), 0.0f);
    for (size_t t = 0; t < mesh.targets.size(); ++t) {
      if (mesh.targets[t].moved.empty()) continue;
      moves = true;
      const float w = t < weights.size() ? std::clamp(weights[t], -1.0f, 1.0f) : 0.0f;  // the bounds assume |w| <= 1
      if (!(w == shown[t])) shown[t] = w, changed = true;
    }
    if (!moves || !changed) continue;
    refit = true;
    blend(o, g, shown);
  }
  if (refit) rtcCommitScene(o.scene);  // a refit: the geometries were created with RTC_BUILD_QUALITY_REFIT
}

// Mesh g of object o, each target t weighted by weights[t] (already clamped), into its
// current vertices and normals and its Embree geometry.
void RenderScene::blend(Object& o, size_t g, const std::vector<float>& weights) {
  const Mesh& mesh = o.meshes[g];
  auto& p = o.current[g];
  auto& n = o.currentNormals[g];
  p = mesh.positions;
  n = mesh.normals;
  // Every target that moves a vertex carries normal deltas (given, or addNormalDeltas), so
  // with no target weighted the mesh is at rest, its normals too.
  for (size_t t = 0; t < mesh.targets.size(); ++t) {
    const float w = weights[t];
    if (w == 0.0f) continue;
    const auto& target = mesh.targets[t];
    const bool moves = !target.positionDeltas.empty(), turns = !target.normalDeltas.empty();
    for (const uint32_t i : target.moved) {
      if (moves) p[i] += w * target.positionDeltas[i];
      if (turns) n[i] += w * target.normalDeltas[i];
    }
  }
  // Only the turned normals left the unit sphere; a vertex two targets share is normalized
  // twice, which leaves it as it was.
  for (size_t t = 0; t < mesh.targets.size(); ++t) {
    if (weights[t] == 0.0f || mesh.targets[t].normalDeltas.empty()) continue;
    for (const uint32_t i : mesh.targets[t].moved) {
      const float len = glm::length(n[i]);
      n[i] = len > 0 ? n[i] / len : glm::vec3(0, 1, 0);
    }
  }
  fillVertices(o.geometries[g], p, false);
  rtcUpdateGeometryBuffer(o.geometries[g], RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(o.geometries[g]);
}

// The instance's object bounds, carried to the world by their corners.
void RenderScene::extendWorldBox(Box& box, const Instance& inst, const glm::mat4& toWorld) const {
  const Object& o = objects_[static_cast<size_t>(inst.object)];
  const glm::vec3 lo = o.bounds.lo, hi = o.bounds.hi;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z);
    box.extend(glm::vec3(toWorld * glm::vec4(corner, 1.0f)));
  }
}

void RenderScene::update(const FramePose& pose) {
  // The faces first, each on its own worker: every morphing object belongs to one instance.
  tbb::parallel_for(size_t{0}, instances_.size(), [&](size_t i) {
    const Instance& inst = instances_[i];
    if (inst.node < 0) return;
    Object& o = objects_[static_cast<size_t>(inst.object)];
    if (o.morphing) morph(o, pose.weights[static_cast<size_t>(inst.node)]);
  });
  for (auto& inst : instances_) {
    if (inst.node >= 0) inst.toWorld = pose.world[static_cast<size_t>(inst.node)];
    inst.normalToWorld = glm::transpose(glm::inverse(glm::mat3(inst.toWorld)));
    rtcSetGeometryTransform(inst.geometry, 0, RTC_FORMAT_FLOAT4X4_COLUMN_MAJOR, &inst.toWorld[0][0]);
    rtcCommitGeometry(inst.geometry);
  }
  boxesAt(pose, partBoxes_, figureBoxes_);
  rtcCommitScene(top_);
  rtcCommitScene(figures_);
  checkDevice();
}

void RenderScene::boxesAt(const FramePose& pose, std::vector<Box>& parts, std::vector<Box>& figures) const {
  parts.clear();
  figures.assign(figureBoxes_.size(), Box{});
  for (const Instance& inst : instances_) {
    if (inst.figure < 0) continue;
    Box part;
    extendWorldBox(part, inst, pose.world[static_cast<size_t>(inst.node)]);
    parts.push_back(part);
    Box& figure = figures[static_cast<size_t>(inst.figure)];
    figure.extend(part.lo), figure.extend(part.hi);
  }
}

std::vector<Box> RenderScene::figureBoxesAt(const FramePose& pose) const {
  std::vector<Box> parts, figures;
  boxesAt(pose, parts, figures);
  return figures;
}

std::vector<Box> RenderScene::figureSpace(const AnimationClip& clip, int64_t first, int64_t last) const {
  std::vector<Box> space(figureBoxes_.size());
  for (int64_t f = first; f <= last; ++f) {
    const std::vector<Box> boxes = figureBoxesAt(clip.pose(f));
    for (size_t i = 0; i < boxes.size(); ++i)
      if (!boxes[i].empty()) space[i].extend(boxes[i].lo), space[i].extend(boxes[i].hi);
  }
  return space;
}

SurfaceHit RenderScene::surface(const RTCRayHit& rh) const {
  SurfaceHit s = surfaceBeforeUnit(rh);
  unitNormals(s.normal, s.geometric);
  return s;
}

void RenderScene::forEachWorldMesh(
    const std::function<void(const Mesh&, const std::vector<glm::vec3>&, const std::vector<glm::vec3>&, bool)>& visit)
    const {
  std::vector<glm::vec3> positions, normals;
  for (const Instance& inst : instances_) {
    const Object& o = objects_[static_cast<size_t>(inst.object)];
    for (size_t g = 0; g < o.meshes.size(); ++g) {
      const Mesh& mesh = o.meshes[g];
      const auto& pos = o.morphing ? o.current[g] : mesh.positions;
      const auto& nrm = o.morphing ? o.currentNormals[g] : mesh.normals;
      positions.resize(pos.size()), normals.resize(nrm.size());
      for (size_t v = 0; v < pos.size(); ++v) positions[v] = glm::vec3(inst.toWorld * glm::vec4(pos[v], 1.0f));
      for (size_t v = 0; v < nrm.size(); ++v) normals[v] = glm::normalize(inst.normalToWorld * nrm[v]);
      visit(mesh, positions, normals, inst.node >= 0);
    }
  }
}

SurfaceHit RenderScene::surfaceBeforeUnit(const RTCRayHit& rh) const {
  const Instance& inst = instances_[rh.hit.instID[0]];
  const Object& o = objects_[static_cast<size_t>(inst.object)];
  const Mesh& mesh = o.meshes[rh.hit.geomID];
  const auto& pos = o.morphing ? o.current[rh.hit.geomID] : mesh.positions;
  const auto& nrm = o.morphing ? o.currentNormals[rh.hit.geomID] : mesh.normals;
  const uint32_t* tri = &mesh.indices[3 * static_cast<size_t>(rh.hit.primID)];
  const float u = rh.hit.u, v = rh.hit.v, w = 1.0f - u - v;
  SurfaceHit s;
  s.position = glm::vec3(rh.ray.org_x, rh.ray.org_y, rh.ray.org_z) +
               rh.ray.tfar * glm::vec3(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
  const glm::vec3 n = w * nrm[tri[0]] + u * nrm[tri[1]] + v * nrm[tri[2]];
  const glm::vec3 ng = glm::cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]);
  s.normal = inst.normalToWorld * n;
  s.geometric = inst.normalToWorld * ng;
  if (!mesh.uvw.empty()) s.uvw = w * mesh.uvw[tri[0]] + u * mesh.uvw[tri[1]] + v * mesh.uvw[tri[2]];
  s.material = &mesh.material;
  s.figure = inst.node >= 0;
  return s;
}

void RenderScene::figureBounds(const FramePose& pose, glm::vec3& lo, glm::vec3& hi) const {
  lo = glm::vec3(1e30f), hi = glm::vec3(-1e30f);
  for (const auto& inst : instances_) {
    if (inst.node < 0) continue;
    const glm::mat4& m = pose.world[static_cast<size_t>(inst.node)];
    for (const auto& mesh : objects_[static_cast<size_t>(inst.object)].meshes)
      for (const auto& p : mesh.positions) {
        const glm::vec3 q = glm::vec3(m * glm::vec4(p, 1.0f));
        lo = glm::min(lo, q), hi = glm::max(hi, q);
      }
  }
}

}  // namespace animconv::render
