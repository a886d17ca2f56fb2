#pragma once
// Framing: where each kind of shot puts the camera and how wide it opens, from the figures'
// heads and hands over every frame of the shot (figure_track.h): a hand is framed at every
// frame its agent gestures in (from a gesture's start to its end in score.json), so a
// gesture stroke stays inside the film; hands at rest may leave a close frame.
//
//   establishing (apex): perpendicular to the line of interest, every agent's head, hands and
//     waist, for a group the line between the two agents farthest apart;
//   over-the-shoulder (external): behind and beside the listener's head, the speaker's head,
//     chest and waist (a medium shot), and the gesturing hands;
//   closer (internal): the speaker from 40 degrees off the line toward the cameras' side, at
//     the distance that frames head, chest and gesturing hands in about 24 degrees;
//   reaction: the listener the same way from the speaker's side, in about 20 degrees.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "direction/figure_track.h"
#include "direction/idiom_net.h"
#include "scene/scene.h"

namespace animconv::direction {

struct CameraPose {
  glm::vec3 position{0.0f}, target{0, 0, -1};
  float fovDegrees = 30;
};

// From `eye`, the aim and vertical field of view that keep every point inside a film of
// `aspect`, `margin` (a fraction of the half height) spare on every side; the field of view
// is clamped to [minFov, maxFov] degrees.
CameraPose aimAt(glm::vec3 eye, const std::vector<glm::vec3>& points, float aspect, float margin, float minFov,
                 float maxFov);

// Per agent of the track, per frame: whether the agent's hands are gesturing.
using Gesturing = std::vector<std::vector<bool>>;

// Frames first..last, inclusive.
struct FrameSpan {
  int64_t first = 0, last = 0;
};

// The camera of a planned shot over the frames of `spans` (the first span's first frame places
// the agents): one shot's frames, or those of every shot of one camera setup (direct.h).
CameraPose frameShot(const PlannedShot& shot, const std::vector<FrameSpan>& spans, const scene::Scene& scene,
                     const FigureTrack& track, const Gesturing& gesturing, float aspect);

// The fixed default two-shot: perpendicular to the line between the two agents (in a group, the
// two farthest apart), on the cameras' side, at a 28 degree field of view, from 0.12 m above
// the figures' tops (`figureTop`) down 1.27 m, every agent and 0.4 m on either side; the eye
// 0.18 m above the frame's centre, looking slightly down. A group's shot stands back by as
// much as its nearest agent stands in front of the group's centre.
CameraPose defaultTwoShot(const scene::Scene& scene, float figureTop, float aspect);

}  // namespace animconv::direction
