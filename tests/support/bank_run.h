#pragma once
// The bank scene through the real stages up to `animconv direct` (Festival speaks, the
// PaT-Nets behave, motion animates), made once per build of animconv and shared by the test
// processes (CTest runs each case as its own process): a lock file serializes them, a stamp of
// the binary and the scene says whether the folder is current.
#include <filesystem>
#include <string>

#include <glm/vec3.hpp>

#include "behavior/score.h"
#include "direction/shots.h"
#include "speech/timeline.h"
#include "test_support.h"

namespace animconv::test {

struct BankRun {
  std::filesystem::path dir;
  speech::Timeline timeline;
  behavior::Score score;
  direction::ShotList shots;
};

const BankRun& bankRun();

// animconv <args> --out dir; the test fails with the program's output when it fails.
CommandResult animconvIn(const std::string& args, const std::filesystem::path& out);

// A copy of `scene` (a scene file) with stage.camera replaced by `cameraJson`, written into `dir`.
std::filesystem::path sceneWithCamera(const std::filesystem::path& scene, const std::string& cameraJson,
                                      const std::filesystem::path& dir);

// The point p on the film of `shot`'s camera in [-1, 1]^2 (x right, y up); z <= 0 behind it.
glm::dvec3 onFilm(const direction::Shot& shot, double aspect, glm::dvec3 p);

// A fresh run folder holding the shared run's speech.json, score.json and animation.glb.
std::filesystem::path copyOfBankRun(const std::string& name);

// The same with the shared run's shots.json: a folder ready for render and export.
std::filesystem::path copyOfDirectedBankRun(const std::string& name);

}  // namespace animconv::test
