#pragma once
// The set the agents stand in, built from primitives described by the scene's `stage`
// section: the floor, the back wall with its baseboard, and the props (the teller's counter,
// the check on it, boxes and panels).
#include <vector>

#include "render/mesh.h"
#include "scene/scene.h"

namespace animconv::render {

std::vector<Mesh> buildSet(const scene::Stage& stage);

// An axis-aligned box of `size` whose bottom face is centred on `base`, turned `degrees`
// about y; flat normals, and uvw running 0..1 across the box for procedural patterns.
Mesh boxMesh(glm::vec3 base, glm::vec3 size, float degrees, const Material& material);

}  // namespace animconv::render
