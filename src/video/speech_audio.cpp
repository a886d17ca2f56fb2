#include "video/speech_audio.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
}

#include <algorithm>
#include <memory>

#include "core/error.h"
#include "video/libav_error.h"

namespace animconv::video {
namespace {

struct FormatCloser {
  void operator()(AVFormatContext* f) const { avformat_close_input(&f); }
};
struct CodecFreer {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct SwrFreer {
  void operator()(SwrContext* s) const { swr_free(&s); }
};
struct FrameFreer {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketFreer {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};

// Appends what the resampler gives for `in` (nullptr flushes its delay line).
void resampleInto(SwrContext* swr, const AVFrame* in, std::vector<float>& out) {
  const int inSamples = in ? in->nb_samples : 0;
  const int room = swr_get_out_samples(swr, inSamples) + 16;
  const size_t at = out.size();
  out.resize(at + static_cast<size_t>(room));
  uint8_t* dst[1] = {reinterpret_cast<uint8_t*>(out.data() + at)};
  const int got = checkAv(swr_convert(swr, dst, room, in ? const_cast<const uint8_t**>(in->extended_data) : nullptr,
                                      inSamples),
                          "resampling the speech");
  out.resize(at + static_cast<size_t>(got));
}

}  // namespace

SpeechAudio loadSpeechAudio(const std::filesystem::path& wav, int sampleRate) {
  if (!std::filesystem::exists(wav))
    throw InputError(wav.string() + ": no such file (run 'animconv speak' first)");
  AVFormatContext* raw = nullptr;
  if (int ret = avformat_open_input(&raw, wav.c_str(), nullptr, nullptr); ret < 0)
    throw InputError(wav.string() + ": cannot read it as audio: " + avErrorText(ret));
  std::unique_ptr<AVFormatContext, FormatCloser> format(raw);
  checkAv(avformat_find_stream_info(format.get(), nullptr), wav.string());
  const AVCodec* decoder = nullptr;
  const int stream = av_find_best_stream(format.get(), AVMEDIA_TYPE_AUDIO, -1, -1, &decoder, 0);
  if (stream < 0 || !decoder) throw InputError(wav.string() + ": holds no audio stream");

  std::unique_ptr<AVCodecContext, CodecFreer> codec(avcodec_alloc_context3(decoder));
  checkAv(avcodec_parameters_to_context(codec.get(), format->streams[stream]->codecpar), wav.string());
  checkAv(avcodec_open2(codec.get(), decoder, nullptr), wav.string() + ": opening the decoder");

  // Speech is one voice: any input layout is mixed down to mono.
  SwrContext* swrRaw = nullptr;
  AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
  checkAv(swr_alloc_set_opts2(&swrRaw, &mono, AV_SAMPLE_FMT_FLT, sampleRate, &codec->ch_layout,
                              codec->sample_fmt, codec->sample_rate, 0, nullptr),
          "setting up the resampler");
  std::unique_ptr<SwrContext, SwrFreer> swr(swrRaw);
  checkAv(swr_init(swr.get()), "setting up the resampler");

  SpeechAudio audio;
  audio.sampleRate = sampleRate;
  std::unique_ptr<AVPacket, PacketFreer> packet(av_packet_alloc());
  std::unique_ptr<AVFrame, FrameFreer> frame(av_frame_alloc());
  auto drain = [&] {
    while (true) {
      int ret = avcodec_receive_frame(codec.get(), frame.get());
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      checkAv(ret, wav.string() + ": decoding");
      resampleInto(swr.get(), frame.get(), audio.samples);
      av_frame_unref(frame.get());
    }
  };
  while (av_read_frame(format.get(), packet.get()) >= 0) {
    if (packet->stream_index == stream) {
      checkAv(avcodec_send_packet(codec.get(), packet.get()), wav.string() + ": decoding");
      drain();
    }
    av_packet_unref(packet.get());
  }
  avcodec_send_packet(codec.get(), nullptr);
  drain();
  resampleInto(swr.get(), nullptr, audio.samples);
  return audio;
}

std::vector<float> audioSpan(const SpeechAudio& audio, int64_t first, int64_t count) {
  std::vector<float> out(static_cast<size_t>(std::max<int64_t>(0, count)), 0.0f);
  const auto have = static_cast<int64_t>(audio.samples.size());
  for (int64_t n = std::max<int64_t>(first, 0); n < std::min(first + count, have); ++n)
    out[static_cast<size_t>(n - first)] = audio.samples[static_cast<size_t>(n)];
  return out;
}

}  // namespace animconv::video
