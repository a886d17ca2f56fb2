#include "render/ray_packets.h"

#include <algorithm>

namespace animconv::render {

namespace {

template <typename Packet, size_t W>
void occludeAs(RTCScene scene, RTCIntersectContext& ctx, RTCRay* rays, size_t count,
               void (*occluded)(const int*, RTCScene, RTCIntersectContext*, Packet*)) {
  alignas(64) Packet p;
  alignas(64) int valid[W];
  for (size_t b = 0; b < count; b += W) {
    const size_t n = std::min(W, count - b);
    for (size_t l = 0; l < W; ++l) {
      // A short last packet repeats its first ray in the idle lanes, which stay invalid.
      const RTCRay& r = rays[b + (l < n ? l : 0)];
      valid[l] = l < n ? -1 : 0;
      p.org_x[l] = r.org_x, p.org_y[l] = r.org_y, p.org_z[l] = r.org_z, p.tnear[l] = r.tnear;
      p.dir_x[l] = r.dir_x, p.dir_y[l] = r.dir_y, p.dir_z[l] = r.dir_z, p.time[l] = r.time;
      p.tfar[l] = r.tfar, p.mask[l] = r.mask, p.id[l] = r.id, p.flags[l] = r.flags;
    }
    occluded(valid, scene, &ctx, &p);
    for (size_t l = 0; l < n; ++l) rays[b + l].tfar = p.tfar[l];
  }
}

}  // namespace

int nativePacketWidth(RTCDevice device) {
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY16_SUPPORTED)) return 16;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY8_SUPPORTED)) return 8;
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_NATIVE_RAY4_SUPPORTED)) return 4;
  return 1;
}

void occludePackets(RTCScene scene, RTCIntersectContext& ctx, RTCRay* rays, size_t count, int width) {
  switch (width) {
    case 16: return occludeAs<RTCRay16, 16>(scene, ctx, rays, count, rtcOccluded16);
    case 8: return occludeAs<RTCRay8, 8>(scene, ctx, rays, count, rtcOccluded8);
    case 4: return occludeAs<RTCRay4, 4>(scene, ctx, rays, count, rtcOccluded4);
    default:
      for (size_t i = 0; i < count; ++i) rtcOccluded1(scene, &ctx, &rays[i]);
  }
}

}  // namespace animconv::render
