#pragma once
// A tile's work per sample as loops over its samples and hits (render/hit_batch.h), each
// loop one step for all of them, so the compiler runs them in SIMD lanes: the film rays'
// directions, the hits' normals, the points the shadow rays aim at, the ambient rays'
// directions, and the shading once Embree has answered. A lane computes what
// render/light_sampling.h computes for one hit, bit for bit, so the set layer, which lights
// its points one by one, agrees with the tiles.
#include <cstddef>

#include "render/camera.h"
#include "render/hit_batch.h"
#include "render/lights.h"

namespace animconv::render {

// The direction of film ray j through film point film[j] (in pixels) to dir, j < n.
void aimFilmRays(const CameraRig& camera, int width, int height, Vec2Lanes film, Vec3Lanes dir, size_t n);

// Makes every hit's normals unit (the batch holds them as RenderScene::surfaceBeforeUnit
// leaves them) and faces them toward the viewer; sets the origin of its occlusion rays.
void finishHits(HitBatch& batch);

// Every hit's shadow ray toward `light`, the shadowing light `l` of the batch: its point on
// the light to lightPoint[l], its direction (target - origin, not unit) to rayDir.
void aimShadowRays(HitBatch& batch, const RenderLight& light, size_t l);

// Every hit's ambient ray `a`: its direction to rayDir.
void aimAmbientRays(HitBatch& batch, size_t a);

// What every hit sends to the camera (to radiance), from the answers of its shadow rays
// (lightOpen) and ambient rays (ambientOpen, of `aoSamples`).
void shadeHits(HitBatch& batch, const LightRig& rig, int aoSamples);

}  // namespace animconv::render
