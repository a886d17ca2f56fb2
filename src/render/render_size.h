#pragma once
// The size and samples a render draws: the scene's `render` section, or a preview's 640x360
// at 1 sample per pixel, then whatever the command line sets. `animconv render`, the mux's
// --verify-frames and the farm's tasks all take them from here.
#include <optional>
#include <utility>

#include "scene/scene.h"

namespace animconv::render {

struct RenderSize {
  int width = 1280, height = 720, spp = 4;  // the scene's defaults (scene/scene.h)
};

inline RenderSize renderSizeFor(const scene::Scene& scene, bool preview,
                                const std::optional<std::pair<int, int>>& resolution, const std::optional<int>& spp) {
  RenderSize size{preview ? 640 : scene.render.width, preview ? 360 : scene.render.height,
                  preview ? 1 : scene.render.spp};
  if (resolution) std::tie(size.width, size.height) = *resolution;
  if (spp) size.spp = *spp;
  return size;
}

}  // namespace animconv::render
