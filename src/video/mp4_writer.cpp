#include "video/mp4_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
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
  AVCodecContext* audioCodec = nullptr;
  AVStream* videoStream = nullptr;
  AVStream* audioStream = nullptr;
  AVFrame* sound = nullptr;
  AVPacket* packet = nullptr;
  int64_t videoFrames = 0;       // written so far
  int64_t lastDts = INT64_MIN;   // of the last video packet, in frames from the clip's start
  AVRational frameTime{1, 30};   // a frame: the video codec's time base
  std::vector<uint8_t> extradata;  // the stream's parameter sets, which every segment must have
  int64_t audioPts = 0;          // in samples
  std::vector<float> pending;    // audio not yet a whole frame_size chunk
  bool headerWritten = false;
  bool finished = false;

  ~Impl() {
    av_frame_free(&sound);
    av_packet_free(&packet);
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

  // The stream's parameters are those of an encoder opened with the settings every segment
  // is encoded with (video/h264_encoder.h): the same size, tags and parameter sets.
  void openVideo(const VideoSettings& v) {
    AVCodecContext* codec = openH264Encoder(v);
    videoStream = avformat_new_stream(format, nullptr);
    const int ret = avcodec_parameters_from_context(videoStream->codecpar, codec);
    frameTime = codec->time_base;
    extradata.assign(codec->extradata, codec->extradata + codec->extradata_size);
    videoStream->time_base = codec->time_base;
    videoStream->avg_frame_rate = codec->framerate;
    avcodec_free_context(&codec);
    checkAv(ret, "video stream");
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

void Mp4Writer::addVideoSegment(const EncodedSegment& segment, int64_t firstFrame) {
  Impl& m = *impl_;
  if (firstFrame != m.videoFrames)
    throw Error(fmt::format("{}: a video segment from frame {} after {} frames", m.shown, firstFrame,
                            m.videoFrames));
  if (segment.width != m.videoStream->codecpar->width || segment.height != m.videoStream->codecpar->height ||
      segment.extradata != m.extradata)
    throw Error(fmt::format("{}: the video segment from frame {} ({}x{}) was encoded with other parameters than "
                            "the stream's", m.shown, firstFrame, segment.width, segment.height));
  for (const SegmentPacket& p : segment.packets) {
    // Each segment's decode times start before its first frame by the same B-frame delay,
    // and end before its last: moved by the frames before it, they rise across the join.
    const int64_t dts = p.dts + firstFrame;
    if (dts <= m.lastDts)
      throw Error(fmt::format("{}: the video segment from frame {} decodes at frame time {}, not after {}",
                              m.shown, firstFrame, dts, m.lastDts));
    m.lastDts = dts;
    checkAv(av_new_packet(m.packet, static_cast<int>(p.data.size())), "video packet");
    std::copy(p.data.begin(), p.data.end(), m.packet->data);
    m.packet->pts = p.pts + firstFrame;
    m.packet->dts = dts;
    m.packet->duration = p.duration;
    m.packet->flags = p.key ? AV_PKT_FLAG_KEY : 0;
    m.packet->stream_index = m.videoStream->index;
    av_packet_rescale_ts(m.packet, m.frameTime, m.videoStream->time_base);
    checkAv(av_interleaved_write_frame(m.format, m.packet), "cannot write " + m.shown);
  }
  m.videoFrames += segment.frames;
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
  m.encode(m.audioCodec, m.audioStream, nullptr);
  checkAv(av_write_trailer(m.format), "cannot write " + m.shown + " (its index)");
  checkAv(avio_closep(&m.format->pb), "cannot write " + m.shown);
  m.finished = true;
}

int64_t Mp4Writer::videoFrames() const { return impl_->videoFrames; }
int64_t Mp4Writer::audioSamples() const { return impl_->audioPts + static_cast<int64_t>(impl_->pending.size()); }

}  // namespace animconv::video
