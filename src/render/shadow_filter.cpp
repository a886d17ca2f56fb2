// Built with -fno-math-errno and -ffp-contract=off, as render/tile_lanes.cpp is: the loops over
// a row vectorize, no clone fuses a multiply and an add, so every clone gives the same bits.
#include "render/shadow_filter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <utility>

#include "render/integrator.h"

#if defined(__x86_64__) && defined(__GNUC__)
#define ANIMCONV_SIMD_CLONES __attribute__((target_clones("default", "avx2", "avx512f")))
#else
#define ANIMCONV_SIMD_CLONES
#endif

namespace animconv::render {

namespace {

// The binomial weights of one axis, C(2r, r + d) / 4^r: a discrete Gaussian with exact
// float weights.
std::vector<float> binomialWeights(int radius) {
  std::vector<float> w(static_cast<size_t>(2 * radius + 1), 0.0f);
  std::vector<double> row{1.0};
  for (int n = 0; n < 2 * radius; ++n) {
    std::vector<double> next(row.size() + 1, 0.0);
    for (size_t k = 0; k < row.size(); ++k) next[k] += row[k], next[k + 1] += row[k];
    row = next;
  }
  double sum = 0;
  for (double v : row) sum += v;
  for (size_t k = 0; k < row.size(); ++k) w[k] = static_cast<float>(row[k] / sum);
  return w;
}

struct RowSums {
  std::vector<float> shadowBlocked, shadowCarried, ambientBlocked, ambientCarried, tolerance;
  // Room for a row and a block past it (addAllNeighbours); a pooled pixel's sums start from
  // its own values (filterShadows).
  void resize(int width, int block) {
    for (auto* v : {&shadowBlocked, &shadowCarried, &ambientBlocked, &ambientCarried, &tolerance})
      v->resize(static_cast<size_t>(width + block));
  }
};

// The weight of a neighbour q of pixel p: the tap's spatial weight times the likeness of their
// normals (n.q to the 8th) and of their depths, its tolerance growing with the offset.
inline float tapWeight(float nx, float ny, float nz, float depth, float tolerance, float qx, float qy, float qz,
                       float qDepth, float spatial, float perOffset) {
  const float n = std::max(nx * qx + ny * qy + nz * qz, 0.0f);
  const float n2 = n * n, n4 = n2 * n2, n8 = n4 * n4;
  const float rel = (qDepth - depth) * tolerance * perOffset;
  return spatial * n8 / (1.0f + rel * rel);
}

// Adds the neighbours at offset (dx, dy) of pixels x0..x1 of row y, their weight `spatial`
// times the likeness of their normal and depth.
ANIMCONV_SIMD_CLONES
void addNeighbours(const ShadowFilm& f, RowSums& sums, int y, int dx, int dy, float spatial, int x0, int x1) {
  const size_t row = static_cast<size_t>(y) * static_cast<size_t>(f.width());
  const size_t other = static_cast<size_t>(y + dy) * static_cast<size_t>(f.width());
  const float* nx = f.normal[0] + row;
  const float* ny = f.normal[1] + row;
  const float* nz = f.normal[2] + row;
  const float* depth = f.depth + row;
  const float* qx = f.normal[0] + other + dx;
  const float* qy = f.normal[1] + other + dx;
  const float* qz = f.normal[2] + other + dx;
  const float* qDepth = f.depth + other + dx;
  const float* qsb = f.shadowBlocked + other + dx;
  const float* qsc = f.shadowCarried + other + dx;
  const float* qab = f.ambientBlocked + other + dx;
  const float* qac = f.ambientCarried + other + dx;
  float* sb = sums.shadowBlocked.data();
  float* sc = sums.shadowCarried.data();
  float* ab = sums.ambientBlocked.data();
  float* ac = sums.ambientCarried.data();
  const float* tolerance = sums.tolerance.data();
  const float perOffset = 1.0f / static_cast<float>(std::abs(dx) + std::abs(dy));
#pragma GCC ivdep
  for (int x = x0; x < x1; ++x) {
    const float w = tapWeight(nx[x], ny[x], nz[x], depth[x], tolerance[x], qx[x], qy[x], qz[x], qDepth[x], spatial, perOffset);
    sb[x] += w * qsb[x], sc[x] += w * qsc[x], ab[x] += w * qab[x], ac[x] += w * qac[x];
  }
}

// Pixels x0..x1 of row y whose every neighbour within `radius` lies in the film: all their
// neighbours at once, in addNeighbours' order (dy, then dx), so each pixel's sums take the
// same steps and give the same bits; a block of kBlock pixels keeps its sums and its own
// guides in registers across the taps, where addNeighbours loads and stores them for every
// offset. A block past x1 computes lanes it does not keep: the row below holds pixels to read
// (the row is inside the film by the radius), and RowSums has room for a block past the row.
constexpr int kBlock = 16;

ANIMCONV_SIMD_CLONES
void addAllNeighbours(const ShadowFilm& f, RowSums& sums, int y, int radius, const std::vector<float>& k, int x0, int x1) {
  const size_t width = static_cast<size_t>(f.width());
  const size_t row = static_cast<size_t>(y) * width;
  for (int bx = x0; bx < x1; bx += kBlock) {
    const size_t at = row + static_cast<size_t>(bx), i0 = static_cast<size_t>(bx);
    float sb[kBlock], sc[kBlock], ab[kBlock], ac[kBlock], nx[kBlock], ny[kBlock], nz[kBlock], depth[kBlock], tolerance[kBlock];
    for (int i = 0; i < kBlock; ++i) {
      const size_t p = at + static_cast<size_t>(i), x = i0 + static_cast<size_t>(i);
      sb[i] = sums.shadowBlocked[x], sc[i] = sums.shadowCarried[x], ab[i] = sums.ambientBlocked[x], ac[i] = sums.ambientCarried[x];
      nx[i] = f.normal[0][p], ny[i] = f.normal[1][p], nz[i] = f.normal[2][p], depth[i] = f.depth[p];
      tolerance[i] = sums.tolerance[x];
    }
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const float spatial = k[static_cast<size_t>(dx + radius)] * k[static_cast<size_t>(dy + radius)];
        const float perOffset = 1.0f / static_cast<float>(std::abs(dx) + std::abs(dy));
        const size_t q0 = static_cast<size_t>(static_cast<ptrdiff_t>(at) + static_cast<ptrdiff_t>(dy) * static_cast<ptrdiff_t>(width) + dx);
        const float* qx = f.normal[0] + q0;
        const float* qy = f.normal[1] + q0;
        const float* qz = f.normal[2] + q0;
        const float* qDepth = f.depth + q0;
        const float* qsb = f.shadowBlocked + q0;
        const float* qsc = f.shadowCarried + q0;
        const float* qab = f.ambientBlocked + q0;
        const float* qac = f.ambientCarried + q0;
        for (int i = 0; i < kBlock; ++i) {
          const float w = tapWeight(nx[i], ny[i], nz[i], depth[i], tolerance[i], qx[i], qy[i], qz[i], qDepth[i], spatial, perOffset);
          sb[i] += w * qsb[i], sc[i] += w * qsc[i], ab[i] += w * qab[i], ac[i] += w * qac[i];
        }
      }
    const int n = std::min(kBlock, x1 - bx);
    for (int i = 0; i < n; ++i) {
      const size_t x = i0 + static_cast<size_t>(i);
      sums.shadowBlocked[x] = sb[i], sums.shadowCarried[x] = sc[i], sums.ambientBlocked[x] = ab[i], sums.ambientCarried[x] = ac[i];
    }
  }
}

// Pixels x0..x1 of row y: their shadow and ambient light times their pooled blocked
// fractions, taken off the unblocked light in `rgb`.
ANIMCONV_SIMD_CLONES
void writeRun(const ShadowFilm& f, const RowSums& sums, int y, int x0, int x1, float* rgb) {
  const size_t row = static_cast<size_t>(y) * static_cast<size_t>(f.width());
#pragma GCC ivdep
  for (int x = x0; x < x1; ++x) {
    const size_t p = row + static_cast<size_t>(x);
    const float sc = sums.shadowCarried[static_cast<size_t>(x)], ac = sums.ambientCarried[static_cast<size_t>(x)];
    const float s = sc > 0.0f ? std::min(sums.shadowBlocked[static_cast<size_t>(x)] / sc, 1.0f) : 0.0f;
    const float a = ac > 0.0f ? std::min(sums.ambientBlocked[static_cast<size_t>(x)] / ac, 1.0f) : 0.0f;
    for (int c = 0; c < 3; ++c) {
      float& v = rgb[3 * p + static_cast<size_t>(c)];
      v = v - s * f.shadowLight[c][p] - a * f.ambientLight[c][p];
    }
  }
}

// Per pixel: whether a pixel of its row within `radius` found light blocked; and whether
// every pixel's guides are finite (ShadowFilm::guidesAreFinite, marked by ShadowFilm::set).
bool blockedNearInRow(const ShadowFilm& f, int radius, std::vector<uint8_t>& near) {
  const int width = f.width(), height = f.height();
  near.assign(f.pixels(), 0);
  std::atomic<bool> finite{true};
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y != rows.end(); ++y) {
      const size_t row = static_cast<size_t>(y) * static_cast<size_t>(width);
      int last = -1 - 2 * radius;  // the last blocked pixel seen, at x + radius
      for (int x = 0; x < width + radius; ++x) {
        const uint8_t marks = x < width ? f.marks(row + static_cast<size_t>(x)) : ShadowFilm::kFinite;
        if (!(marks & ShadowFilm::kFinite)) finite = false;
        if (marks & ShadowFilm::kBlocked) last = x;
        const int at = x - radius;
        if (at >= 0 && x - last <= 2 * radius) near[row + static_cast<size_t>(at)] = 1;
      }
    }
  });
  return finite;
}

}  // namespace

ShadowFilm::ShadowFilm(int width, int height) : width_(width), height_(height) {
  constexpr size_t kArrays = 14;
  const size_t n = pixels();
  // A block of addAllNeighbours may read a block past the last row's end; the floats there are
  // read, never kept.
  storage_.reset(new float[kArrays * n + 2 * kBlock]);
  std::fill_n(storage_.get() + kArrays * n, 2 * kBlock, 0.0f);
  marks_.reset(new uint8_t[n]());
  float* next = storage_.get();
  auto array = [&] {
    float* a = next;
    next += n;
    return a;
  };
  for (int c = 0; c < 3; ++c) shadowLight[c] = array(), ambientLight[c] = array(), normal[c] = array();
  shadowBlocked = array(), shadowCarried = array(), ambientBlocked = array(), ambientCarried = array(), depth = array();
}

void ShadowFilm::beginFrame(const std::shared_ptr<const void>& plate) {
  const bool same = plate && !plate_.owner_before(plate) && !plate.owner_before(plate_);
  if (same) return;
  std::fill_n(marks_.get(), pixels(), uint8_t{0});
  plate_ = plate;
}

int shadowFilterRadius(int spp) {
  if (spp >= 64) return 0;
  int radius = 0;
  while ((2 * radius + 1) * (2 * radius + 1) * spp < 64) ++radius;
  return radius;
}

void filterShadows(const ShadowFilm& f, int radius, Image& image) {
  const std::vector<float> k = binomialWeights(radius);
  const int width = f.width(), height = f.height();
  // Only the pixels that carry light and have blocked light within the radius are pooled
  // (most of a frame drawn through the set layer has neither: no figure comes near its rays,
  // or none of them is blocked); the others' sums would not change a bit of their light, which
  // stays in the image as it is. Each pooled pixel adds its neighbours in the same order as ever.
  std::vector<uint8_t> nearBlocked;
  const bool skipUnshadowed = blockedNearInRow(f, radius, nearBlocked);
  auto pooled = [&](int x, int y) {
    const size_t p = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
    if (!skipUnshadowed) return true;
    if (!(f.marks(p) & ShadowFilm::kCarries)) return false;
    for (int v = std::max(0, y - radius); v <= std::min(height - 1, y + radius); ++v)
      if (nearBlocked[static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(x)]) return true;
    return false;
  };
  tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& rows) {
    RowSums sums;
    std::vector<std::pair<int, int>> runs;  // the row's pixels to pool, [begin, end)
    std::vector<std::pair<int, int>> edges;  // of those, the ones pooled tap by tap
    sums.resize(width, kBlock);
    for (int y = rows.begin(); y != rows.end(); ++y) {
      const size_t row = static_cast<size_t>(y) * static_cast<size_t>(width);
      runs.clear();
      for (int x = 0; x < width; ++x) {
        if (!pooled(x, y)) continue;
        if (!runs.empty() && runs.back().second == x) ++runs.back().second;
        else runs.emplace_back(x, x + 1);
      }
      if (runs.empty()) continue;
      // Each pooled pixel's sums start from the pixel itself, whatever its guides say.
      const float own = k[static_cast<size_t>(radius)] * k[static_cast<size_t>(radius)];
      for (const auto& [begin, end] : runs)
        for (int x = begin; x < end; ++x) {
          const size_t p = row + static_cast<size_t>(x), i = static_cast<size_t>(x);
          sums.tolerance[i] = 1.0f / (kShadowFilterDepthTolerance * f.depth[p]);
          sums.shadowBlocked[i] = own * f.shadowBlocked[p];
          sums.shadowCarried[i] = own * f.shadowCarried[p];
          sums.ambientBlocked[i] = own * f.ambientBlocked[p];
          sums.ambientCarried[i] = own * f.ambientCarried[p];
        }
      // A row whose window lies in the film pools its runs' inner pixels all taps at once;
      // the pixels within the radius of an edge (and every pixel of the other rows) go tap by tap.
      edges.clear();
      if (y >= radius && y + radius < height) {
        for (const auto& [begin, end] : runs) {
          const int a = std::max(begin, radius), b = std::min(end, width - radius);
          if (a >= b) {
            edges.emplace_back(begin, end);
            continue;
          }
          addAllNeighbours(f, sums, y, radius, k, a, b);
          if (begin < a) edges.emplace_back(begin, a);
          if (b < end) edges.emplace_back(b, end);
        }
      } else {
        edges = runs;
      }
      for (int dy = -radius; dy <= radius && !edges.empty(); ++dy) {
        if (y + dy < 0 || y + dy >= height) continue;
        for (int dx = -radius; dx <= radius; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const float spatial = k[static_cast<size_t>(dx + radius)] * k[static_cast<size_t>(dy + radius)];
          const int x0 = std::max(0, -dx), x1 = std::min(width, width - dx);
          for (const auto& [begin, end] : edges)
            if (std::max(x0, begin) < std::min(x1, end))
              addNeighbours(f, sums, y, dx, dy, spatial, std::max(x0, begin), std::min(x1, end));
        }
      }
      for (const auto& [begin, end] : runs) writeRun(f, sums, y, begin, end, image.rgb.data());
    }
  });
}

}  // namespace animconv::render
