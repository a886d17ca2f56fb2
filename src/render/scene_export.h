#pragma once
// One posed frame written for another renderer, so that the quality bench can compare with
// Blender Cycles on the same scene (scripts/bench.d/65-quality, scripts/blender/cycles_frames.py):
// the triangles in world space as Wavefront OBJ with a material per mesh (its linear albedo,
// specular strength and Blinn-Phong exponent in the MTL file), and the camera and lights as JSON
// in animconv's own terms (y up, metres; a light's intensity is its irradiance at one metre).
#include <filesystem>

#include "render/camera.h"
#include "render/lights.h"
#include "render/render_scene.h"

namespace animconv::render {

// Writes <stem>.obj and <stem>.mtl for the scene as the last update posed it.
void writeSceneObj(const RenderScene& scene, const std::filesystem::path& stem);

// Writes the camera (eye, forward, up, vertical field of view, aspect) and the lights.
void writeCameraAndLights(const CameraRig& camera, const LightRig& lights, const std::filesystem::path& json);

}  // namespace animconv::render
