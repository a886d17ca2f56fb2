#pragma once
// `animconv render --plates-only`: the still plate of every shot a render of these frames
// draws through a set layer, traced and written to plates/ (render/plate_files.h), and no
// frame. A farm runs it once before its render tasks (docs/farm.md), which all start at once
// and would otherwise each trace the plates of their shots; then every task reads them. A
// plate or band already in plates/ under its shot's settings key (or a plate that bands of
// another cut tile) is kept, so the pass resumes too.
#include <cstdint>

#include "render/render_animation.h"

namespace animconv::render {

struct PlatePassReport {
  int64_t traced = 0;   // plates (or bands of plates) traced and written now
  int64_t existed = 0;  // plates (or bands) already in plates/, whole and of these settings
  double seconds = 0;
};

// Which of the plates a pass traces: share `index` of `count` of their rows, the plates laid
// end to end in the order their shots first appear and cut into `count` even runs of rows,
// so that a farm's plates array traces them on several nodes at once, more nodes than
// plates too (docs/farm.md). A plate wholly in a share is written whole, a part of one as a
// band (render/plate_files.h); a render reads either.
struct PlateShare {
  int index = 0;
  int count = 1;
};

// The distinct still plates job.frames' shots draw through (one per camera setup: a cut
// back to a setup shares its plate), in the order they first appear; none when the settings
// draw no set layer (its budget, or job.setLayer false).
int64_t stillPlateCount(const RenderJob& job, const AnimationClip& clip);

// The plates of job.frames' shots in `share`. Throws Error when a traced plate cannot be written.
PlatePassReport makeStillPlates(const RenderJob& job, PlateShare share = {});

}  // namespace animconv::render
