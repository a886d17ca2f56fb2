#pragma once
// The direction stage (docs/direction.md): speech.json, score.json and animation.glb in,
// shots.json out. A fixed camera gives one shot for the whole clip; automatic direction runs
// the conversation idiom (idiom_net.h) over the cut points (cut_points.h) and frames every
// shot from the figures over its frames (framing.h). Shots of one camera setup — the same
// kind of shot of the same subject from the same side, as when the idiom returns to the wide
// shot or to the speaker over the listener's shoulder — share one camera, framed over all
// their frames, as a film crew keeps a setup and cuts back to it: the cut back looks the same,
// and the renderer sees the still set from that camera once (render/still_plate.h).
#include <cstddef>
#include <vector>

#include "behavior/score.h"
#include "direction/figure_track.h"
#include "direction/shots.h"
#include "scene/scene.h"
#include "speech/timeline.h"

namespace animconv::direction {

// Throws a located error (the scene's stage.camera.position) when a fixed camera stands
// inside a figure at some frame.
ShotList direct(const scene::Scene& scene, const speech::Timeline& timeline, const behavior::Score& score,
                const FigureTrack& track);

// One shot for the whole clip from the scene's fixed camera, or the default two-shot when the
// scene's camera is automatic or absent (what tests and tools use for a still camera).
ShotList fixedShots(const scene::Scene& scene, const FigureTrack& track);

// The shots grouped by camera setup, each group in order, groups in the order of their first
// shot: the establishing shots together, else by kind, subject, speaker and addressee.
std::vector<std::vector<size_t>> cameraSetups(const std::vector<Shot>& shots);

// The film's aspect the shots are framed for: the scene's resolution.
double filmAspect(const scene::Scene& scene);

}  // namespace animconv::direction
