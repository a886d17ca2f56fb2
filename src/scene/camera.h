#pragma once
// stage.camera: how the conversation is filmed. Either a fixed camera (a position, target
// and field of view, or, without them, the default two-shot) or direction by conversation
// idioms (src/direction/, after He, Cohen and Salesin, "The Virtual Cinematographer",
// SIGGRAPH '96) with the viewer's preferences: which shot kinds it may cut to, the shortest
// shot, and the random stream its choices are drawn from.
#include <array>
#include <string>
#include <vector>

#include "core/json_document.h"

namespace animconv::scene {

using Vec3 = std::array<double, 3>;

// The shot kinds of the conversation idioms, in the order a scene file names them.
inline const std::vector<std::string> kShotKinds = {"establishing", "over-the-shoulder", "closer", "reaction"};

enum class CameraDirection { Fixed, Auto };

struct Camera {
  CameraDirection direction = CameraDirection::Fixed;
  // Fixed: where the camera stands and looks (vertical field of view).
  Vec3 position{0, 1.6, 3.2};
  Vec3 target{0, 1.45, 0};
  double fovDegrees = 40;
  bool isDefault = true;               // fixed without a position: the default two-shot
  // Auto: the viewer's preferences.
  std::vector<std::string> shotKinds = kShotKinds;  // the kinds the idioms may cut to
  double minShotSeconds = 1.5;         // no shot shorter than this ...
  double minReactionSeconds = 1.0;     // ... but a reaction shot, which may be this short
  std::string stream = "direction/idioms";  // the seeded stream of the idioms' choices (core/rng.h)

  bool automatic() const { return direction == CameraDirection::Auto; }
  bool allows(const std::string& kind) const;
};

// `fps` bounds the shortest shot: at least one frame. Every problem is a located Error.
Camera parseCamera(const JsonNode& n, double fps);

}  // namespace animconv::scene
