#pragma once
// Occlusion rays as Embree packets (rtcOccluded4/8/16) of the device's native width. A tile's
// shadow and ambient rays start at neighbouring points, so a packet of consecutive ones shares
// most of its traversal: on the bank frame 16-wide packets measured 14-21 % faster per frame
// than one ray at a time, and the incoherent rtcOccluded1M stream slower than either.
#include <embree3/rtcore.h>

#include <cstddef>

namespace animconv::render {

// The widest packet the device traces natively: 16, 8 or 4; 1 when it has none.
int nativePacketWidth(RTCDevice device);

// Traces rays[0, count) for occlusion in packets of `width` consecutive rays (1: one at a
// time); an occluded ray's tfar becomes -inf, as rtcOccluded1 leaves it.
void occludePackets(RTCScene scene, RTCIntersectContext& ctx, RTCRay* rays, size_t count, int width);

}  // namespace animconv::render
