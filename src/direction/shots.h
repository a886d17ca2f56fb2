#pragma once
// Data contract direct -> render, export, score picture (shots.json): the clip cut into
// shots. Shots follow one another without gap or overlap from frame 0 to the last frame;
// each holds one still camera (a pinhole at `position` looking at `target`, vertical field
// of view `fovDegrees`, framed for the film's `aspect`). Positions are world metres, y up.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace animconv::scene {
struct Scene;
}

namespace animconv::direction {

using Point = std::array<double, 3>;

struct Shot {
  int64_t first = 0, last = 0;    // frames, inclusive
  std::string kind;               // scene::kShotKinds, or "fixed"
  std::string subject;            // the agent the shot is of; "" for a group or a fixed camera
  std::string speaker, addressee; // the line of interest the camera keeps to one side of
  Point position{0, 0, 0};
  Point target{0, 0, -1};
  double fovDegrees = 30;
  std::string reason;             // why the idiom cut here ("turn 3: George answers")

  int64_t frames() const { return last - first + 1; }
};

struct ShotList {
  std::string scene;
  std::string animation;          // animation.glb's asset.extras.hash: the frames it was directed for
  std::string direction;          // "auto" or "fixed"
  double fps = 30;
  int64_t frameCount = 0;
  double aspect = 16.0 / 9.0;     // width / height the shots were framed for
  std::vector<Shot> shots;

  // The shot that holds `frame` (clamped to the clip).
  const Shot& at(int64_t frame) const;
  size_t indexAt(int64_t frame) const;
};

void writeShots(const std::filesystem::path& path, const ShotList& shots);
// Every problem is one located error (file:line:column: json.path: what was expected);
// a missing file names 'animconv direct'. With `scene`, a shot's subject, speaker and
// addressee must be its agents.
ShotList readShots(const std::filesystem::path& path, const scene::Scene* scene = nullptr);
ShotList parseShotsText(std::string text, std::string fileName);

}  // namespace animconv::direction
