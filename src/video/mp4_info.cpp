#include "video/mp4_info.h"

extern "C" {
#include <libavformat/avformat.h>
}

#include "core/error.h"
#include "video/libav_error.h"

namespace animconv::video {

Mp4Info readMp4Info(const std::filesystem::path& mp4) {
  AVFormatContext* format = nullptr;
  if (int ret = avformat_open_input(&format, mp4.c_str(), nullptr, nullptr); ret < 0)
    throw Error(mp4.string() + ": cannot open: " + avErrorText(ret));
  Mp4Info info;
  if (avformat_find_stream_info(format, nullptr) >= 0) {
    if (format->duration != AV_NOPTS_VALUE) info.duration = static_cast<double>(format->duration) / AV_TIME_BASE;
    for (unsigned i = 0; i < format->nb_streams; ++i) {
      const AVStream* s = format->streams[i];
      if (s->codecpar->codec_type == AVMEDIA_TYPE_VIDEO) {
        info.width = s->codecpar->width;
        info.height = s->codecpar->height;
        info.frames = s->nb_frames;
        info.fps = av_q2d(s->avg_frame_rate);
      } else if (s->codecpar->codec_type == AVMEDIA_TYPE_AUDIO) {
        info.hasAudio = true;
      }
    }
  }
  avformat_close_input(&format);
  return info;
}

}  // namespace animconv::video
