#include "video/h264_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}

#include <malloc.h>

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "video/libav_error.h"

namespace animconv::video {

namespace {

// libx264 reads some memory it has not written, so a segment's bytes would depend on what
// the process did before: how many segments it had encoded, which frames it had decoded
// (identical pictures gave different bytes in one process, never in a fresh one). glibc's
// perturbation fills every block malloc hands out with one byte, so each encoder finds the
// same memory in any process. It is process-wide and stays on: every allocation after it
// pays a memset (hence frames are read without OpenImageIO's conversion buffer, mux.cpp).
// Each one-second segment gets a fresh encoder (docs/video.md), and glibc would give each
// closed encoder's buffers back to the kernel, for the next one to fault in and clear again
// (1.1 of 4.2 CPU-s of encoding 480 preview frames): the freed memory is kept for reuse
// instead, and the peak stays one encoder's (about 190 MB at 640x360). The perturbation
// fills a reused block as it fills a fresh one, so the bytes do not change.
void fillAllocatedMemory() {
  static const bool once = [] {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    return mallopt(M_PERTURB, 0x5a) == 1;
  }();
  (void)once;
}

}  // namespace

AVCodecContext* openH264Encoder(const VideoSettings& v) {
  fillAllocatedMemory();
  if (v.width <= 0 || v.height <= 0 || v.width % 2 || v.height % 2)
    throw InputError(fmt::format("{}x{} frames: H.264 in yuv420p needs an even width and height",
                                 v.width, v.height));
  const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
  if (!x264) throw Error("libavcodec was built without libx264");
  av_log_set_level(AV_LOG_ERROR);  // libx264 prints statistics otherwise
  AVCodecContext* codec = avcodec_alloc_context3(x264);
  const AVRational rate = av_d2q(v.fps, 1001000);
  codec->width = v.width;
  codec->height = v.height;
  codec->framerate = rate;
  codec->time_base = av_inv_q(rate);
  codec->pix_fmt = AV_PIX_FMT_YUV420P;
  // A key frame at least every 2 s, for seeking; every segment starts with one anyway.
  codec->gop_size = std::max(1, static_cast<int>(std::lround(2 * v.fps)));
  codec->thread_count = v.threads;
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = AVCOL_TRC_BT709;
  codec->colorspace = AVCOL_SPC_BT709;
  codec->color_range = AVCOL_RANGE_MPEG;
  // MP4 keeps the parameter sets once, in the stream's header; segments share them.
  codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(codec->priv_data, "preset", v.preset.c_str(), 0);
  av_opt_set_double(codec->priv_data, "crf", v.crf, 0);
  const int ret = avcodec_open2(codec, x264, nullptr);
  if (ret < 0) {
    avcodec_free_context(&codec);
    checkAv(ret, "opening libx264");
  }
  return codec;
}

}  // namespace animconv::video
