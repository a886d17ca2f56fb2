#pragma once
// The scene the renderer draws, as one glTF 2.0 binary (`animconv export`, written as
// scene.glb): animation.glb's figures and their animation "conversation", plus
//   - the set (`render::buildSet`): floor, wall and props as meshes under a node "set", each
//     with a metallic-roughness material whose base colour is the renderer's albedo;
//   - the lights (`render::lightsFor`) as KHR_lights_punctual point lights under "lights",
//     with the intensity (candela) that gives the renderer's irradiance at the stage centre;
//   - the camera: one perspective camera on a node "camera" whose translation and rotation are
//     keyed at every frame with STEP interpolation in the "conversation" animation, so it cuts
//     where shots.json cuts; and one still camera node per shot, "shot-NN <kind> <subject>".
// Standard glTF only, so Blender, three.js and the Khronos validator read it.
#include <filesystem>
#include <string>

#include "direction/shots.h"
#include "scene/scene.h"

namespace animconv::gltf_export {

std::string buildSceneGlb(const scene::Scene& scene, const std::filesystem::path& animationGlb,
                          const direction::ShotList& shots);

}  // namespace animconv::gltf_export
