#include "video/clip.h"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.h"
#include "core/time.h"

namespace animconv::video {

ClipRange clipRange(double duration, double fps,
                    const std::optional<std::pair<int64_t, int64_t>>& frames) {
  if (!(fps > 0)) throw InputError(fmt::format("frame rate must be positive, found {}", fps));
  const int64_t total = frameCount(duration, fps);
  if (total <= 0) throw InputError("the speech timeline is empty: nothing to mux");
  ClipRange clip{0, total - 1, fps};
  if (frames) {
    if (frames->first >= total)
      throw InputError(fmt::format("--frames {}:{}: the conversation has frames 0:{} only",
                                   frames->first, frames->second, total - 1));
    clip.first = frames->first;
    clip.last = std::min(frames->second, total - 1);
  }
  return clip;
}

}  // namespace animconv::video
