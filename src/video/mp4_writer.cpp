#include "video/mp4_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "video/libav_error.h"

namespace animconv::video {

struct Mp4Writer::Impl {
  std::filesystem::path path;
  std::string shown;  // the file named in errors
  AVFormatContext* format = nullptr;
  AVCodecContext* videoCodec = nullptr;
  AVCodecContext* audioCodec = nullptr;
  AVStream* videoStream = nullptr;
  AVStream* audioStream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* picture = nullptr;
  AVFrame* sound = nullptr;
  AVPacket* packet = nullptr;
  int64_t videoPts = 0;          // in frames
  int64_t audioPts = 0;          // in samples
  std::vector<float> pending;    // audio not yet a whole frame_size chunk
  bool headerWritten = false;
  bool finished = false;

  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&picture);
    av_frame_free(&sound);
    av_packet_free(&packet);
    avcodec_free_context(&videoCodec);
    avcodec_free_context(&audioCodec);
    if (format) {
      if (format->pb) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends one frame (nullptr: flush) and writes every packet the encoder gives back.
  void encode(AVCodecContext* codec, AVStream* stream, const AVFrame* frame) {
    checkAv(avcodec_send_frame(codec, frame), "encoding " + shown);
    while (true) {
      int ret = avcodec_receive_packet(codec, packet);
      if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
      checkAv(ret, "encoding " + shown);
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      checkAv(av_interleaved_write_frame(format, packet), "cannot write " + shown);
    }
  }

  void encodeAudioChunk(const float* samples, int count) {
    checkAv(av_frame_make_writable(sound), "audio frame");
    sound->nb_samples = count;
    std::memcpy(sound->data[0], samples, sizeof(float) * static_cast<size_t>(count));
    sound->pts = audioPts;
    audioPts += count;
    encode(audioCodec, audioStream, sound);
  }

  void openVideo(const VideoSettings& v) {
    if (v.width <= 0 || v.height <= 0 || v.width % 2 || v.height % 2)
      throw InputError(fmt::format("{}x{} frames: H.264 in yuv420p needs an even width and height",
                                   v.width, v.height));
    const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
    if (!x264) throw Error("libavcodec was built without libx264");
    videoStream = avformat_new_stream(format, nullptr);
    videoCodec = avcodec_alloc_context3(x264);
    const AVRational rate = av_d2q(v.fps, 1001000);
    videoCodec->width = v.width;
    videoCodec->height = v.height;
    videoCodec->framerate = rate;
    videoCodec->time_base = av_inv_q(rate);
    videoCodec->pix_fmt = AV_PIX_FMT_YUV420P;
    videoCodec->gop_size = std::max(1, static_cast<int>(std::lround(2 * v.fps)));  // a key frame every 2 s, for seeking
    videoCodec->thread_count = v.threads;
    videoCodec->color_primaries = AVCOL_PRI_BT709;
    videoCodec->color_trc = AVCOL_TRC_BT709;
    videoCodec->colorspace = AVCOL_SPC_BT709;
    videoCodec->color_range = AVCOL_RANGE_MPEG;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) videoCodec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(videoCodec->priv_data, "preset", v.preset.c_str(), 0);
    av_opt_set_double(videoCodec->priv_data, "crf", v.crf, 0);
    checkAv(avcodec_open2(videoCodec, x264, nullptr), "opening libx264");
    checkAv(avcodec_parameters_from_context(videoStream->codecpar, videoCodec), "video stream");
    videoStream->time_base = videoCodec->time_base;
    videoStream->avg_frame_rate = rate;

    picture = av_frame_alloc();
    picture->format = AV_PIX_FMT_YUV420P;
    picture->width = v.width;
    picture->height = v.height;
    checkAv(av_frame_get_buffer(picture, 0), "video frame");
    sws = sws_getContext(v.width, v.height, AV_PIX_FMT_RGB24, v.width, v.height, AV_PIX_FMT_YUV420P,
                         SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
    if (!sws) throw Error("libswscale cannot convert RGB to yuv420p");
    // Full-range RGB in, limited-range BT.709 YCbCr out: what the stream is tagged with.
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }

  void openAudio(const AudioSettings& a) {
    const AVCodec* aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
    if (!aac) throw Error("libavcodec has no AAC encoder");
    audioStream = avformat_new_stream(format, nullptr);
    audioCodec = avcodec_alloc_context3(aac);
    audioCodec->sample_fmt = AV_SAMPLE_FMT_FLTP;
    audioCodec->sample_rate = a.sampleRate;
    audioCodec->bit_rate = a.bitRate;
    audioCodec->time_base = AVRational{1, a.sampleRate};
    av_channel_layout_default(&audioCodec->ch_layout, 1);
    audioCodec->flags |= AV_CODEC_FLAG_BITEXACT;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) audioCodec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    checkAv(avcodec_open2(audioCodec, aac, nullptr), "opening the AAC encoder");
    checkAv(avcodec_parameters_from_context(audioStream->codecpar, audioCodec), "audio stream");
    audioStream->time_base = audioCodec->time_base;

    sound = av_frame_alloc();
    sound->format = AV_SAMPLE_FMT_FLTP;
    sound->sample_rate = a.sampleRate;
    sound->nb_samples = audioCodec->frame_size;
    checkAv(av_channel_layout_copy(&sound->ch_layout, &audioCodec->ch_layout), "audio frame");
    checkAv(av_frame_get_buffer(sound, 0), "audio frame");
  }
};

Mp4Writer::Mp4Writer(const std::filesystem::path& path, const VideoSettings& video,
                     const AudioSettings& audio, const std::filesystem::path& shownAs)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.shown = (shownAs.empty() ? path : shownAs).string();
  // The format is named, not guessed: the file is written under a temporary name.
  av_log_set_level(AV_LOG_ERROR);  // libx264 and the AAC encoder print statistics otherwise
  checkAv(avformat_alloc_output_context2(&m.format, nullptr, "mp4", path.c_str()), "MP4 muxer");
  m.format->flags |= AVFMT_FLAG_BITEXACT;  // no library version strings: same bytes across builds
  m.packet = av_packet_alloc();
  m.openVideo(video);
  m.openAudio(audio);
  checkAv(avio_open(&m.format->pb, path.c_str(), AVIO_FLAG_WRITE), "cannot write " + m.shown);
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);
  int ret = avformat_write_header(m.format, &options);
  av_dict_free(&options);
  checkAv(ret, "cannot write " + m.shown + " (its header)");
  m.headerWritten = true;
}

Mp4Writer::~Mp4Writer() = default;

void Mp4Writer::addVideoFrame(const uint8_t* rgb, std::ptrdiff_t stride) {
  Impl& m = *impl_;
  checkAv(av_frame_make_writable(m.picture), "video frame");
  const uint8_t* src[1] = {rgb};
  const int srcStride[1] = {static_cast<int>(stride)};
  sws_scale(m.sws, src, srcStride, 0, m.videoCodec->height, m.picture->data, m.picture->linesize);
  m.picture->pts = m.videoPts++;
  m.encode(m.videoCodec, m.videoStream, m.picture);
}

void Mp4Writer::addAudio(const float* samples, size_t count) {
  Impl& m = *impl_;
  m.pending.insert(m.pending.end(), samples, samples + count);
  const auto chunk = static_cast<size_t>(m.audioCodec->frame_size);
  size_t at = 0;
  for (; m.pending.size() - at >= chunk; at += chunk)
    m.encodeAudioChunk(m.pending.data() + at, static_cast<int>(chunk));
  m.pending.erase(m.pending.begin(), m.pending.begin() + static_cast<std::ptrdiff_t>(at));
}

void Mp4Writer::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  if (!m.pending.empty()) m.encodeAudioChunk(m.pending.data(), static_cast<int>(m.pending.size()));
  m.pending.clear();
  m.encode(m.videoCodec, m.videoStream, nullptr);
  m.encode(m.audioCodec, m.audioStream, nullptr);
  checkAv(av_write_trailer(m.format), "cannot write " + m.shown + " (its index)");
  checkAv(avio_closep(&m.format->pb), "cannot write " + m.shown);
  m.finished = true;
}

int64_t Mp4Writer::videoFrames() const { return impl_->videoPts; }
int64_t Mp4Writer::audioSamples() const { return impl_->audioPts + static_cast<int64_t>(impl_->pending.size()); }

}  // namespace animconv::video
