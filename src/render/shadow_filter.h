#pragma once
// The shadow filter: an edge-aware, deterministic filter of how much of its light each
// pixel's occlusion rays found blocked. At a few samples per pixel a soft shadow is a
// fraction that each pixel estimates from a handful of rays, hence grain; the neighbouring
// pixels on the same surface estimate nearly the same fraction. So the filter pools the
// blocked and the carried light of the pixels around, weighted by how alike their depth and
// normal are (a cross-bilateral filter, as in Dammertz et al., "Edge-Avoiding A-Trous
// Wavelet Transform for fast Global Illumination Filtering", 2010, with the blocked fraction
// filtered apart from the light it darkens, as in Heitz et al., "Combining Analytic Direct
// Illumination and Stochastic Shadows", 2018). Only the fraction is pooled, never the
// colour: a pixel keeps its own albedo, highlight and unshadowed light, so texture and
// edges stay sharp, and albedo needs no guide. Shadow rays and ambient rays are pooled apart.
//
// No denoising library is packaged for Debian 12 (Open Image Denoise is not), so the filter
// is written here. It is a pure function of the frame's buffers with fixed weights and no
// transcendental functions; built like render/tile_lanes.cpp (no fused multiply-adds), it
// gives the same bytes for any thread count and every SIMD clone.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::render {

struct Image;

// How far a neighbour's depth may stray, per pixel of offset, as a share of the pixel's own
// before its weight halves: a surface seen at a grazing angle changes depth by well under a
// percent per pixel, a figure in front of the wall by tens of percent.
inline constexpr float kShadowFilterDepthTolerance = 0.02f;

// What the filter reads of a frame, per pixel (row after row), as the mean over its samples.
// A sample's light splits in three: what would reach the camera if no occlusion ray were
// blocked (the unblocked light, which the frame's image holds until the filter takes the
// blocked shares off it); of it, `shadowLight` is what its shadow rays carry and
// `ambientLight` what its ambient rays carry; `shadowBlocked` and `ambientBlocked` are the
// luminance of the part of those its rays found blocked, `shadowCarried` and
// `ambientCarried` the luminance of the whole.
class ShadowFilm {
 public:
  ShadowFilm(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  size_t pixels() const { return static_cast<size_t>(width_) * static_cast<size_t>(height_); }

  struct Pixel {
    glm::vec3 shadowLight{0.0f}, ambientLight{0.0f};
    float shadowBlocked = 0, shadowCarried = 0, ambientBlocked = 0, ambientCarried = 0;
    float depth = 0;           // along the film rays; the background counts as far away
    glm::vec3 normal{0.0f};    // the mean of the samples' shading normals, facing the camera
  };
  // Also marks whether the pixel's rays carry light and whether any of it was blocked: the
  // filter pools only the pixels those marks say it may need to, so a pixel's light and
  // blocked fractions are written through set(). `plain`: the pixel is a still pixel of the
  // frame's plate whose rays carry nothing, so `p` holds the plate's depth and normal alone.
  // Inline, so that a tile's sums go from registers to the arrays (a Pixel built in memory
  // and read back whole stalled on its own stores).
  void set(size_t pixel, const Pixel& p, bool plain = false) {
    for (int c = 0; c < 3; ++c) {
      shadowLight[c][pixel] = p.shadowLight[c], ambientLight[c][pixel] = p.ambientLight[c];
      normal[c][pixel] = p.normal[c];
    }
    shadowBlocked[pixel] = p.shadowBlocked, shadowCarried[pixel] = p.shadowCarried;
    ambientBlocked[pixel] = p.ambientBlocked, ambientCarried[pixel] = p.ambientCarried;
    depth[pixel] = p.depth;
    bool carries = false;
    for (int c = 0; c < 3; ++c) carries = carries || p.shadowLight[c] != 0.0f || p.ambientLight[c] != 0.0f;
    const bool blocked = p.shadowBlocked != 0.0f || p.ambientBlocked != 0.0f;
    marks_[pixel] = static_cast<uint8_t>((carries ? kCarries : 0) | (blocked ? kBlocked : 0) | (plain ? kPlain : 0) |
                                         (guidesAreFinite(p) ? kFinite : 0));
  }
  // Whether the filter's weights and sums are finite for a pixel: depth positive and finite
  // (its tolerance too), normal of at most unit-ish length, fractions finite and small. Then
  // a pixel that carries no light keeps its unblocked light whatever its sums, and one with no
  // blocked light within the radius pools a blocked fraction of exactly zero (and keeps it
  // too); a frame with any other pixel has every pixel pooled in full.
  static bool guidesAreFinite(const Pixel& p) {
    constexpr float kLarge = 1e30f;
    if (!(p.depth > 0.0f && p.depth < kLarge) || !(1.0f / (kShadowFilterDepthTolerance * p.depth) < kLarge))
      return false;
    for (int c = 0; c < 3; ++c)
      if (!(std::abs(p.normal[c]) <= 2.0f)) return false;
    for (const float v : {p.shadowBlocked, p.shadowCarried, p.ambientBlocked, p.ambientCarried})
      if (!(std::abs(v) < kLarge)) return false;
    return true;
  }
  // kFinite: the pixel's guides and fractions are finite, so the filter may skip the pixels
  // pooling cannot change (a frame with any other pixel is pooled in full).
  static constexpr uint8_t kCarries = 1, kBlocked = 2, kPlain = 4, kFinite = 8;
  uint8_t marks(size_t pixel) const { return marks_[pixel]; }

  // The film is kept from frame to frame (render/integrator.h): a pixel set plain on the
  // frame's plate still holds those values, and need not be written again. A frame on another
  // plate (or on none) forgets every plain mark first.
  void beginFrame(const std::shared_ptr<const void>& plate);
  bool plain(size_t pixel) const { return (marks_[pixel] & kPlain) != 0; }

  // One array per quantity, for loops that vectorize.
  float* shadowLight[3];
  float* ambientLight[3];
  float *shadowBlocked, *shadowCarried, *ambientBlocked, *ambientCarried, *depth;
  float* normal[3];

 private:
  int width_, height_;
  // Every pixel is written before it is read: the storage is not cleared (at 1280x720 that
  // would cost a tenth of the frame's time in stores).
  std::unique_ptr<float[]> storage_;
  std::unique_ptr<uint8_t[]> marks_;
  std::weak_ptr<const void> plate_;  // the plate of the plain marks
};

// The radius of the filter for `spp` samples per pixel: wide enough that it pools about 64
// samples, none from 64 samples per pixel up (then the pixel's own rays suffice, and a
// reference image is not blurred).
int shadowFilterRadius(int spp);

// `image` (linear RGB, the film's size) holds each pixel's unblocked light; takes off each
// pixel's shadow and ambient light times its blocked fractions pooled over (2 radius + 1)^2
// pixels. The unblocked light is kept in the image, not in the film: most pixels have nothing
// blocked near them and keep it as it is, so the filter neither reads nor writes them.
void filterShadows(const ShadowFilm& film, int radius, Image& image);

// The luminance that weighs light in the pooled fractions (Rec. 709).
inline float luminance(glm::vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

}  // namespace animconv::render
