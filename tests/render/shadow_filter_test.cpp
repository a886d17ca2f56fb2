// The shadow filter (render/shadow_filter.h) on films made in the test: it pools the blocked
// fraction of light over a surface, so grain falls; it does not pool across a depth or a
// normal edge, nor across albedo (it never touches the colour); the same film gives the same
// bits for any thread count; and its radius follows the sample count.
#include <catch2/catch.hpp>

#include <tbb/task_arena.h>

#include <cmath>
#include <random>

#include "render/integrator.h"
#include "render/shadow_filter.h"

using namespace animconv::render;

namespace {

// A frame as a render hands it to the filter: the film, and the image of each pixel's
// unblocked light.
struct Frame {
  ShadowFilm film;
  Image unblocked;
  Frame(int width, int height) : film(width, height) {
    unblocked.width = width, unblocked.height = height;
    unblocked.rgb.assign(film.pixels() * 3, 0.0f);
  }
  void set(size_t p, glm::vec3 light, const ShadowFilm::Pixel& split) {
    for (int c = 0; c < 3; ++c) unblocked.rgb[3 * p + static_cast<size_t>(c)] = light[c];
    film.set(p, split);
  }
};

// A film of one surface facing the camera at 3 m, lit by 1 through its shadow rays, each
// pixel finding a fraction `blocked(x, y)` of that blocked; albedo(x, y) scales its light.
template <typename Blocked, typename Albedo>
Frame flatFrame(int width, int height, Blocked blocked, Albedo albedo) {
  Frame frame(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ShadowFilm::Pixel p;
      const float a = albedo(x, y);
      p.shadowLight = glm::vec3(a);  // of an unshadowed light of 1.2 a, what the shadow rays carry
      p.shadowCarried = luminance(p.shadowLight);
      p.shadowBlocked = blocked(x, y) * p.shadowCarried;
      p.depth = 3.0f;
      p.normal = {0.0f, 0.0f, 1.0f};
      frame.set(static_cast<size_t>(y * width + x), glm::vec3(0.2f * a + a), p);
    }
  return frame;
}

Image filtered(const Frame& frame, int radius) {
  Image out = frame.unblocked;
  filterShadows(frame.film, radius, out);
  return out;
}

// The fraction of the shadow rays' light a filtered pixel lost.
float lostAt(const Image& image, const Frame& frame, int x, int y) {
  const size_t p = static_cast<size_t>(y * frame.film.width() + x);
  return (frame.unblocked.rgb[3 * p] - image.rgb[3 * p]) / frame.film.shadowLight[0][p];
}

}  // namespace

TEST_CASE("the shadow filter pools a surface's blocked light, so its grain falls", "[render]") {
  std::mt19937 rng(5);
  std::bernoulli_distribution ray(0.4);
  // Four rays per pixel, 40 % of them blocked: a soft shadow's grain.
  std::vector<float> blocked(64 * 64);
  for (float& b : blocked) b = static_cast<float>(ray(rng) + ray(rng) + ray(rng) + ray(rng)) / 4.0f;
  const Frame film = flatFrame(64, 64, [&](int x, int y) { return blocked[static_cast<size_t>(y * 64 + x)]; },
                                   [](int, int) { return 0.7f; });
  const Image out = filtered(film, shadowFilterRadius(4));
  double before = 0, after = 0, mean = 0;
  int n = 0;
  for (int y = 8; y < 56; ++y)
    for (int x = 8; x < 56; ++x, ++n) {
      const float b = blocked[static_cast<size_t>(y * 64 + x)], a = lostAt(out, film, x, y);
      before += (b - 0.4) * (b - 0.4), after += (a - 0.4) * (a - 0.4), mean += a;
    }
  INFO("RMS of the blocked fraction: " << std::sqrt(before / n) << " before, " << std::sqrt(after / n) << " after");
  CHECK(std::abs(mean / n - 0.4) < 0.02);          // the shadow stays as dark
  CHECK(std::sqrt(after / n) < 0.3 * std::sqrt(before / n));  // its grain falls by more than 3x
}

TEST_CASE("the shadow filter keeps a shadow's edge at a depth or normal edge and the albedo's", "[render]") {
  // Left half in full shadow, right half lit; then the halves differ only in depth, only in
  // normal, or in neither (a shadow edge on one surface, which the filter may soften).
  for (const char* edge : {"depth", "normal"}) {
    Frame film = flatFrame(32, 16, [](int x, int) { return x < 16 ? 1.0f : 0.0f; }, [](int, int) { return 0.5f; });
    for (int y = 0; y < 16; ++y)
      for (int x = 16; x < 32; ++x) {
        const size_t p = static_cast<size_t>(y * 32 + x);
        if (std::string(edge) == "depth") film.film.depth[p] = 2.0f;  // 1 m in front of the left half
        else film.film.normal[0][p] = 1.0f, film.film.normal[2][p] = 0.0f;  // a corner
      }
    const Image out = filtered(film, 4);
    INFO(edge << " edge: the pixels beside it lost " << lostAt(out, film, 15, 8) << " and " << lostAt(out, film, 16, 8));
    CHECK(lostAt(out, film, 15, 8) > 0.97f);
    CHECK(lostAt(out, film, 16, 8) < 0.03f);
  }
  // Albedo is no guide, and needs none: a checkerboard of albedo under an even half shadow
  // keeps its contrast, since only the blocked fraction is pooled.
  const Frame film = flatFrame(32, 32, [](int, int) { return 0.5f; },
                                   [](int x, int y) { return ((x / 2 + y / 2) % 2) ? 0.9f : 0.1f; });
  const Image out = filtered(film, 4);
  for (int y = 4; y < 28; ++y)
    for (int x = 4; x < 28; ++x) CHECK(std::abs(lostAt(out, film, x, y) - 0.5f) < 1e-5f);
}

TEST_CASE("the shadow filter gives the same bits for 1, 2 and 7 threads", "[render]") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  Frame film = flatFrame(97, 61, [&](int, int) { return u(rng); }, [&](int, int) { return 0.2f + 0.8f * u(rng); });
  for (size_t p = 0; p < film.film.pixels(); ++p) film.film.depth[p] = 2.0f + u(rng), film.film.normal[1][p] = u(rng);
  std::vector<float> reference;
  for (const int threads : {1, 2, 7}) {
    tbb::task_arena arena(threads);
    Image out;
    arena.execute([&] { out = filtered(film, 2); });
    if (reference.empty()) reference = out.rgb;
    CHECK(out.rgb == reference);
  }
}

TEST_CASE("the shadow filter pools about 64 samples, and none from 64 samples per pixel", "[render]") {
  CHECK(shadowFilterRadius(1) == 4);
  CHECK(shadowFilterRadius(4) == 2);
  CHECK(shadowFilterRadius(16) == 1);
  CHECK(shadowFilterRadius(64) == 0);
  CHECK(shadowFilterRadius(1024) == 0);
  // Radius 0 leaves every pixel as its own rays found it.
  const Frame film = flatFrame(8, 8, [](int x, int y) { return ((x + y) % 3) / 2.0f; }, [](int, int) { return 0.6f; });
  const Image out = filtered(film, 0);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) CHECK(std::abs(lostAt(out, film, x, y) - ((x + y) % 3) / 2.0f) < 1e-5f);
}

TEST_CASE("the shadow filter skips only pixels whose light pooling cannot change", "[render]") {
  // A film drawn through the set layer: most pixels' rays carry no light a figure could
  // block, or none of it blocked; a patch is in a grainy shadow. The filter pools only where
  // blocked light lies within its radius, and gives the bits that pooling every pixel gives:
  // a pixel that fails ShadowFilm::guidesAreFinite (a normal of length 1e5, far from the shadow)
  // makes it pool every pixel; the weights of that pixel's window overflow to infinity there.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const int width = 80, height = 48, radius = shadowFilterRadius(1);
  // Each film is written as a render writes it, through ShadowFilm::set(); `whole` has the bad pixel.
  const int badX = 55, badY = 4;
  Frame film(width, height), whole(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      ShadowFilm::Pixel p;
      const float a = 0.2f + 0.8f * u(rng);
      const glm::vec3 unblocked(1.2f * a);
      // Rays no figure comes near carry nothing the filter pools; a patch is in a grainy shadow.
      if (x >= 20 && x <= 60) p.shadowLight = glm::vec3(a), p.ambientLight = glm::vec3(0.1f * a);
      p.shadowCarried = luminance(p.shadowLight), p.ambientCarried = luminance(p.ambientLight);
      if (x > 30 && x < 45 && y > 15 && y < 30) p.shadowBlocked = std::floor(2.0f * u(rng)) * p.shadowCarried;
      p.depth = 2.0f + u(rng);
      p.normal = {0.0f, 0.3f * u(rng), 1.0f};
      const size_t i = static_cast<size_t>(y * width + x);
      film.set(i, unblocked, p);
      if (x == badX && y == badY) p.normal = {0.0f, 0.0f, 1e5f};
      whole.set(i, unblocked, p);
    }
  const Image skipping = filtered(film, radius);
  const Image pooledAll = filtered(whole, radius);
  size_t same = 0, compared = 0, shadowed = 0, spoiled = 0, spoiledSkipping = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t p = static_cast<size_t>(y * width + x);
      if (std::abs(x - badX) <= radius && std::abs(y - badY) <= radius) {  // the bad pixel pools, and is pooled
        spoiled += !std::isfinite(pooledAll.rgb[3 * p]);
        spoiledSkipping += !std::isfinite(skipping.rgb[3 * p]);
        continue;
      }
      ++compared;
      same += std::equal(&skipping.rgb[3 * p], &skipping.rgb[3 * p + 3], &pooledAll.rgb[3 * p]);
      shadowed += skipping.rgb[3 * p] < film.unblocked.rgb[3 * p];
    }
  CHECK(same == compared);
  CHECK(shadowed > 100);  // the patch's shadow was pooled
  // Far from any blocked light, only the fallback pools the bad pixel's window: its NaN shows
  // in every pixel of it in `whole`, never in `film`.
  CHECK(spoiled == static_cast<size_t>((2 * radius + 1) * (2 * radius + 1)));
  CHECK(spoiledSkipping == 0);
}
