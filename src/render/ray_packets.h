#pragma once
// Occlusion rays as Embree packets (rtcOccluded4/8/16) of the device's native width. A tile's
// shadow rays start at neighbouring points and aim at one light, and its ambient rays leave
// neighbouring points, so a packet of consecutive ones shares most of its traversal: on the
// bank frame 16-wide packets measured 14-21 % faster per frame than one ray at a time, and
// the incoherent rtcOccluded1M stream slower than either.
#include <embree3/rtcore.h>

#include <cstddef>
#include <vector>

#include "render/lanes.h"

namespace animconv::render {

// How occlusion rays go to Embree; scripts/bench.d/60-render measures each.
enum class OcclusionRays { Packets, OneByOne, Stream };

// The widest packet the device traces natively: 16, 8 or 4; 1 when it has none.
int nativePacketWidth(RTCDevice device);

// Traces rays[0, count) for occlusion in packets of `width` consecutive rays (1: one at a
// time); an occluded ray's tfar becomes -inf, as rtcOccluded1 leaves it.
void occludePackets(RTCScene scene, RTCIntersectContext& ctx, RTCRay* rays, size_t count, int width);

// A batch of occlusion rays kept in Embree's packet layout (RTCRay4/8/16: each field an
// array of `width` lanes). The tile's loops write the rays as arrays of lanes, which are
// copied in a packet at a time, and Embree traces the packets where they lie.
class OcclusionPackets {
 public:
  explicit OcclusionPackets(int width);

  // Rays j in [0, count): from origin[j] along dir[j] (not unit), t in [0, tfar].
  void load(size_t count, Vec3Lanes origin, Vec3Lanes dir, float tfar);
  void occlude(RTCScene scene, RTCIntersectContext& ctx, OcclusionRays how);
  size_t size() const { return count_; }
  bool blocked(size_t j) const { return lane(j, kTfar) < 0.0f; }  // Embree sets tfar to -inf
  // Adds 1 to open[j] for each ray j nothing blocked.
  void countOpen(float* open) const;
  // The rays as Embree's single-ray records, in order (for the raw-Embree replay).
  void appendTo(std::vector<RTCRay>& rays) const;

 private:
  enum Field { kOrgX, kOrgY, kOrgZ, kTnear, kDirX, kDirY, kDirZ, kTime, kTfar, kMask, kId, kFlags, kFields };
  struct alignas(64) Block {
    float f[16];
  };
  float* field(size_t packet, Field f) { return data() + packet * kFields * width_ + f * width_; }
  float lane(size_t j, Field f) const { return data()[(j >> shift_) * kFields * width_ + f * width_ + (j & (width_ - 1))]; }
  float* data() { return reinterpret_cast<float*>(storage_.data()); }
  const float* data() const { return reinterpret_cast<const float*>(storage_.data()); }
  RTCRay single(size_t j) const;

  size_t width_;  // lanes per packet: 16, 8 or 4
  size_t shift_;  // log2 of width_
  bool native_;   // whether the device traces packets at all
  size_t count_ = 0, packets_ = 0;
  std::vector<Block> storage_;
  // The valid masks of a full packet and of the last one; Embree loads them as vectors, so
  // they are aligned as the widest packet is.
  alignas(64) int full_[16], last_[16];
};

}  // namespace animconv::render
