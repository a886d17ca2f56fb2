#include "render/hit_batch.h"

namespace animconv::render {

void HitBatch::reset(size_t capacity, size_t shadowLights, size_t aoSamples) {
  size_ = 0;
  // Arrays of `capacity` floats: eleven vectors, the film points, five scalars, six per
  // light, two per ambient ray and the ambient count.
  const size_t lanes = 11 * 3 + 2 + 5 + shadowLights * 6 + aoSamples * 2 + 1;
  if (capacity == capacity_ && storage_.size() == lanes * (capacity + 16) && lightDisc.size() == shadowLights &&
      ambientDisc.size() == aoSamples)
    return;  // the same shape as the last tile's: the arrays stand
  capacity_ = capacity;
  // Arrays a whole number of pages long would all start at the same offset in a page and
  // compete for the same few cache sets; a line of padding each spreads them out.
  const size_t stride = capacity + 16;
  storage_.assign(lanes * stride, 0.0f);
  float* next = storage_.data();
  auto one = [&] {
    float* a = next;
    next += stride;
    return a;
  };
  auto two = [&] { return Vec2Lanes{one(), one()}; };
  auto three = [&] { return Vec3Lanes{one(), one(), one()}; };
  position = three(), normal = three(), geometric = three(), toViewer = three(), albedo = three();
  origin = three(), rayDir = three(), radiance = three();
  unblocked = three(), shadowLight = three(), ambientLight = three();
  film = two();
  specular = one(), shininess = one(), figure = one(), shadowBlocked = one(), ambientBlocked = one();
  lightDisc.clear(), lightPoint.clear(), lightOpen.clear(), ambientDisc.clear();
  for (size_t l = 0; l < shadowLights; ++l) lightDisc.push_back(two()), lightPoint.push_back(three()), lightOpen.push_back(one());
  for (size_t a = 0; a < aoSamples; ++a) ambientDisc.push_back(two());
  ambientOpen = one();
}

}  // namespace animconv::render
