#include "render/ray_packets.h"

#include <algorithm>
#include <cstring>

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

OcclusionPackets::OcclusionPackets(int width)
    : width_(width >= 16 ? 16 : width >= 8 ? 8 : 4), shift_(width_ == 16 ? 4 : width_ == 8 ? 3 : 2), native_(width >= 4) {
  std::fill_n(full_, 16, -1);
  std::fill_n(last_, 16, 0);
}

void OcclusionPackets::load(size_t count, Vec3Lanes origin, Vec3Lanes dir, float tfar) {
  count_ = count;
  packets_ = (count + width_ - 1) / width_;
  const size_t blocks = packets_ * kFields * width_ / 16;  // kFields * width_ is a multiple of 16
  if (storage_.size() < blocks) {
    // The fields no ray changes are written once, when the packets are made.
    const size_t had = storage_.size() * 16 / (kFields * width_);
    storage_.resize(blocks);
    for (size_t p = had; p < storage_.size() * 16 / (kFields * width_); ++p) {
      std::fill_n(field(p, kTnear), width_, 0.0f);
      std::fill_n(field(p, kTime), width_, 0.0f);
      std::fill_n(reinterpret_cast<unsigned*>(field(p, kMask)), width_, 0xFFFFFFFFu);
      std::fill_n(reinterpret_cast<unsigned*>(field(p, kId)), width_, 0u);
      std::fill_n(reinterpret_cast<unsigned*>(field(p, kFlags)), width_, 0u);
    }
  }
  const size_t bytes = width_ * sizeof(float);
  for (size_t p = 0; p < packets_; ++p) {
    const size_t j = p * width_;
    if (j + width_ <= count) {
      std::memcpy(field(p, kOrgX), origin.x + j, bytes), std::memcpy(field(p, kOrgY), origin.y + j, bytes);
      std::memcpy(field(p, kOrgZ), origin.z + j, bytes), std::memcpy(field(p, kDirX), dir.x + j, bytes);
      std::memcpy(field(p, kDirY), dir.y + j, bytes), std::memcpy(field(p, kDirZ), dir.z + j, bytes);
    } else {
      // A short last packet repeats its first ray in the idle lanes, which stay invalid.
      for (size_t l = 0; l < width_; ++l) {
        const size_t r = j + (j + l < count ? l : 0);
        field(p, kOrgX)[l] = origin.x[r], field(p, kOrgY)[l] = origin.y[r], field(p, kOrgZ)[l] = origin.z[r];
        field(p, kDirX)[l] = dir.x[r], field(p, kDirY)[l] = dir.y[r], field(p, kDirZ)[l] = dir.z[r];
        last_[l] = j + l < count ? -1 : 0;
      }
    }
    std::fill_n(field(p, kTfar), width_, tfar);
  }
}

RTCRay OcclusionPackets::single(size_t j) const {
  RTCRay r;
  r.org_x = lane(j, kOrgX), r.org_y = lane(j, kOrgY), r.org_z = lane(j, kOrgZ), r.tnear = 0.0f;
  r.dir_x = lane(j, kDirX), r.dir_y = lane(j, kDirY), r.dir_z = lane(j, kDirZ), r.time = 0.0f;
  r.tfar = lane(j, kTfar), r.mask = 0xFFFFFFFFu, r.id = 0, r.flags = 0;
  return r;
}

void OcclusionPackets::occlude(RTCScene scene, RTCIntersectContext& ctx, OcclusionRays how) {
  if (count_ == 0) return;
  if (how == OcclusionRays::Packets && native_) {
    for (size_t p = 0; p < packets_; ++p) {
      const int* valid = (p + 1) * width_ <= count_ ? full_ : last_;
      void* packet = field(p, kOrgX);
      if (width_ == 16) rtcOccluded16(valid, scene, &ctx, static_cast<RTCRay16*>(packet));
      else if (width_ == 8) rtcOccluded8(valid, scene, &ctx, static_cast<RTCRay8*>(packet));
      else rtcOccluded4(valid, scene, &ctx, static_cast<RTCRay4*>(packet));
    }
    return;
  }
  std::vector<RTCRay> rays;
  appendTo(rays);
  if (how == OcclusionRays::Stream) rtcOccluded1M(scene, &ctx, rays.data(), static_cast<unsigned>(rays.size()), sizeof(RTCRay));
  else for (RTCRay& r : rays) rtcOccluded1(scene, &ctx, &r);
  for (size_t j = 0; j < count_; ++j) field(j >> shift_, kTfar)[j & (width_ - 1)] = rays[j].tfar;
}

void OcclusionPackets::countOpen(float* open) const {
  for (size_t p = 0; p < packets_; ++p) {
    const float* tfar = data() + p * kFields * width_ + kTfar * width_;
    const size_t n = std::min(width_, count_ - p * width_);
    for (size_t l = 0; l < n; ++l) open[p * width_ + l] += tfar[l] < 0.0f ? 0.0f : 1.0f;
  }
}

void OcclusionPackets::appendTo(std::vector<RTCRay>& rays) const {
  for (size_t j = 0; j < count_; ++j) rays.push_back(single(j));
}

}  // namespace animconv::render
