#pragma once
// Still plates kept on disk beside the frames (<run>/plates/), so that another render of the
// same camera at the same settings — a killed render resumed, a farm task after another of
// the same shot, a render of more frames — reads the plate instead of tracing it again. A plate
// is a pure function of its shot's settings key (render/frame_key.h: the stage, the render
// settings, the renderer's version and the shot's camera), which names its file and is kept
// inside it; a file with another key, size or damage is not used and is written again.
// A render keeps only the plates of its own clip at its own settings: the frames folder holds
// one render's frames, so the plates of other settings (an earlier size, spp or camera) are
// as stale as frames of them would be, and would otherwise pile up, megabytes each.
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/still_plate.h"

namespace animconv::render {

class PlateFiles {
 public:
  explicit PlateFiles(const std::filesystem::path& framesDir);
  // The plate stored for `settingsKey`, width x height pixels with `spp` samples per pixel:
  // its file, or else band files (saveBand) whose rows tile the plate; null when there is
  // none to use.
  std::shared_ptr<const StillPlate> load(const std::string& settingsKey, int width, int height, size_t spp) const;
  // Whether load() would find that plate, from the files' headers and lengths alone.
  bool has(const std::string& settingsKey, int width, int height, size_t spp) const;
  // Writes the plate atomically; returns false when it could not (a full disk). To a render
  // that only costs the next render the tracing, so it is not an error there.
  bool save(const std::string& settingsKey, const StillPlate& plate) const;
  // Rows first..end-1 of that plate, `width` pixels each: a band, as a farm's plates tasks
  // trace a plate between them (docs/farm.md). Atomic, as save().
  bool saveBand(const std::string& settingsKey, int width, int first, int end, const StillPlate& band) const;
  // Whether those rows are on disk: that band, whole and of this key, or the whole plate
  // (its file, or bands of any cut that tile it), so that a pass resumes whatever the
  // shares of the run before.
  bool hasBand(const std::string& settingsKey, int width, int height, int first, int end, size_t spp) const;
  std::filesystem::path bandPathFor(const std::string& settingsKey, int first, int end) const;
  std::filesystem::path pathFor(const std::string& settingsKey) const;
  // Removes every plate and band in plates/ but those of `settingsKeys` (whole files, not
  // the temporaries of plates being written); returns how many it removed.
  int64_t removeAllBut(const std::vector<std::string>& settingsKeys) const;
  // Removes the temporaries of plates that a killed render was writing; returns how many.
  // Only when no render may be writing in the run folder (renders share its lock, and two
  // farm tasks may write the same plate at once): the mux, which holds the folder alone.
  int64_t removeTemporaries() const;

 private:
  bool bandUsable(const std::string& settingsKey, int width, int first, int end, size_t spp) const;
  std::vector<std::pair<int, int>> bandsOf(const std::string& settingsKey, int width, int height, size_t spp) const;
  std::filesystem::path dir_;
};

}  // namespace animconv::render
