#include "video/libav_error.h"

extern "C" {
#include <libavutil/error.h>
}

#include "core/error.h"

namespace animconv::video {

std::string avErrorText(int ret) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(ret, buf, sizeof buf);
  return buf;
}

int checkAv(int ret, const std::string& what) {
  if (ret < 0) throw Error(what + ": " + avErrorText(ret));
  return ret;
}

}  // namespace animconv::video
