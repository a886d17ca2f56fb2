#include "video/segment_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libswscale/swscale.h>
}

#include <fmt/core.h>

#include <string_view>
#include <vector>

#include "core/error.h"
#include "video/libav_error.h"

namespace animconv::video {

struct SegmentEncoder::Impl {
  AVCodecContext* codec = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* picture = nullptr;
  AVPacket* packet = nullptr;
  EncodedSegment segment;
  bool finished = false;

  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&picture);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
  }

  // Sends one picture (nullptr: flush) and keeps every packet the encoder gives back.
  void encode(const AVFrame* frame) {
    checkAv(avcodec_send_frame(codec, frame), "encoding a video segment");
    while (true) {
      const int ret = avcodec_receive_packet(codec, packet);
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      checkAv(ret, "encoding a video segment");
      SegmentPacket p;
      p.pts = packet->pts;
      p.dts = packet->dts;
      p.duration = packet->duration;
      p.key = (packet->flags & AV_PKT_FLAG_KEY) != 0;
      p.data.assign(packet->data, packet->data + packet->size);
      segment.packets.push_back(std::move(p));
      av_packet_unref(packet);
    }
  }
};

SegmentEncoder::SegmentEncoder(const VideoSettings& v, std::string key) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.codec = openH264Encoder(v);
  m.segment.key = std::move(key);
  m.segment.width = v.width;
  m.segment.height = v.height;
  m.segment.extradata.assign(m.codec->extradata, m.codec->extradata + m.codec->extradata_size);
  m.packet = av_packet_alloc();
  m.picture = av_frame_alloc();
  m.picture->format = AV_PIX_FMT_YUV420P;
  m.picture->width = v.width;
  m.picture->height = v.height;
  checkAv(av_frame_get_buffer(m.picture, 0), "video frame");
  m.sws = sws_getContext(v.width, v.height, AV_PIX_FMT_RGB24, v.width, v.height, AV_PIX_FMT_YUV420P,
                         SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
  if (!m.sws) throw Error("libswscale cannot convert RGB to yuv420p");
  // Full-range RGB in, limited-range BT.709 YCbCr out: what the stream is tagged with.
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(m.sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
}

SegmentEncoder::~SegmentEncoder() = default;

void SegmentEncoder::addFrame(const uint8_t* rgb, std::ptrdiff_t stride) {
  Impl& m = *impl_;
  checkAv(av_frame_make_writable(m.picture), "video frame");
  const uint8_t* src[1] = {rgb};
  const int srcStride[1] = {static_cast<int>(stride)};
  sws_scale(m.sws, src, srcStride, 0, m.codec->height, m.picture->data, m.picture->linesize);
  m.picture->pts = m.segment.frames++;
  m.encode(m.picture);
}

EncodedSegment SegmentEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) throw Error("SegmentEncoder::finish called twice");
  m.encode(nullptr);
  m.finished = true;
  if (static_cast<int64_t>(m.segment.packets.size()) != m.segment.frames)
    throw Error(fmt::format("libx264 gave {} packets for a segment of {} frames", m.segment.packets.size(),
                            m.segment.frames));
  return std::move(m.segment);
}

const std::string& libx264Build() {
  static const std::string build = [] {
    VideoSettings probe;
    probe.width = probe.height = 16;
    probe.threads = 1;
    probe.preset = "ultrafast";
    SegmentEncoder encoder(probe, {});
    const std::vector<uint8_t> black(16 * 16 * 3, 0);
    encoder.addFrame(black.data(), 16 * 3);
    const EncodedSegment segment = encoder.finish();
    // libx264's user-data SEI: "x264 - core N rREV HASH - H.264/MPEG-4 AVC codec - ...".
    const std::string_view name = "x264 - core ";
    for (const SegmentPacket& p : segment.packets) {
      const std::string_view data(reinterpret_cast<const char*>(p.data.data()), p.data.size());
      const size_t at = data.find(name);
      if (at == std::string_view::npos) continue;
      const size_t end = data.find(" - H.264", at);
      if (end != std::string_view::npos) return std::string(data.substr(at, end - at));
    }
    return std::string("x264 (build not named in its stream)");
  }();
  return build;
}

}  // namespace animconv::video
