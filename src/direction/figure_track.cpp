#include "direction/figure_track.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include "core/error.h"
#include "direction/animation_glb.h"
#include "direction/figure_nodes.h"

namespace animconv::direction {

namespace {

double extraNumber(const tinygltf::Value& extras, const char* key, double fallback) {
  if (!extras.IsObject() || !extras.Has(key)) return fallback;
  const auto& v = extras.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

std::string extraString(const tinygltf::Value& extras, const char* key) {
  if (!extras.IsObject() || !extras.Has(key) || !extras.Get(key).IsString()) return "";
  return extras.Get(key).Get<std::string>();
}

// Every figure at frame `f`: the nodes posed by the frame's keys over the rest pose and carried
// down the tree into the world; each mesh's box joins its figure's body and its part (the head,
// a hand), and the sacroiliac and vt10 joints give the pelvis and the chest.
std::vector<FigureFrame> poseFrame(const tinygltf::Model& m, const FigureNodes& nodes, size_t agentCount, int64_t f) {
  std::vector<FigureFrame> frame(agentCount);
  Trs pose = nodes.rest;
  applyChannels(pose, nodes.animated, f);
  std::vector<glm::mat4> world(m.nodes.size());
  for (int idx : nodes.tree.order) {
    const auto i = static_cast<size_t>(idx);
    const glm::mat4 l = glm::translate(glm::mat4(1.0f), pose.t[i]) * glm::mat4_cast(pose.r[i]) *
                        glm::scale(glm::mat4(1.0f), pose.s[i]);
    world[i] = nodes.tree.parent[i] >= 0 ? world[static_cast<size_t>(nodes.tree.parent[i])] * l : l;
    FigureFrame& ff = frame[static_cast<size_t>(nodes.parts.agentOf[i])];
    const std::string& name = m.nodes[i].name;
    if (name.ends_with("/sacroiliac")) ff.pelvis = glm::vec3(world[i][3]);
    if (name.ends_with("/vt10")) ff.chest = glm::vec3(world[i][3]);
    if (nodes.local[i].empty()) continue;
    Bounds b;
    for (const glm::vec3& c : nodes.local[i].corners()) b.add(glm::vec3(world[i] * glm::vec4(c, 1.0f)));
    ff.body.add(b);
    if (nodes.parts.partOf[i] == kHead) ff.head.add(b);
    if (nodes.parts.partOf[i] == kLeftHand) ff.leftHand.add(b);
    if (nodes.parts.partOf[i] == kRightHand) ff.rightHand.add(b);
  }
  return frame;
}

}  // namespace

size_t FigureTrack::agentIndex(const std::string& name) const {
  for (size_t i = 0; i < agents.size(); ++i)
    if (agents[i] == name) return i;
  throw InputError("animation.glb has no figure named '" + name + "'; run 'animconv animate' again");
}

FigureTrack FigureTrack::load(const std::filesystem::path& glb) {
  const std::string src = glb.string();
  const tinygltf::Model m = readAnimationGlb(glb);

  FigureTrack track;
  track.fps = extraNumber(m.asset.extras, "fps", 30);
  track.frameCount = static_cast<int64_t>(extraNumber(m.asset.extras, "frameCount", 0));
  track.scene = extraString(m.asset.extras, "scene");
  track.hash = extraString(m.asset.extras, "hash");
  if (!(track.fps > 0) || track.frameCount < 1) throw InputError(src + ": asset.extras needs fps and frameCount");

  const FigureNodes nodes = readFigureNodes(m, track.frameCount, src, track.agents);
  track.frames_.assign(track.agents.size(), std::vector<FigureFrame>(static_cast<size_t>(track.frameCount)));
  for (int64_t f = 0; f < track.frameCount; ++f) {
    const std::vector<FigureFrame> frame = poseFrame(m, nodes, track.agents.size(), f);
    for (size_t a = 0; a < frame.size(); ++a) track.frames_[a][static_cast<size_t>(f)] = frame[a];
  }
  return track;
}

}  // namespace animconv::direction
