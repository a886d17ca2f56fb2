// Bad input to the direction stage and to shots.json's reader: one located error each
// (file:line:column: json.path: what was expected), exit 2, nothing written.
#include <catch2/catch.hpp>

#include <algorithm>

#include "bank_run.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "direction/shots.h"
#include "scene/scene.h"

using namespace animconv;

namespace {

// The bank scene with its camera replaced by `camera` (on the camera's own line), loaded.
std::string cameraError(const std::string& camera) {
  std::string text = readFile("scenes/bank.json");
  const std::string own = R"("camera": {"direction": "auto"})";
  const size_t at = text.find(own);
  REQUIRE(at != std::string::npos);
  text.replace(at, own.size(), "\"camera\": " + camera);
  try {
    scene::loadSceneText(text, "camera.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

// "camera.json:LINE:COLUMN: " of `needle` on the camera's line of the scene above.
std::string at(const std::string& camera, const std::string& needle) {
  const std::string text = readFile("scenes/bank.json");
  const size_t pos = text.find(R"("camera": {"direction": "auto"})");
  const int line = static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n')) + 1;
  const size_t lineStart = text.rfind('\n', pos) + 1;
  const size_t column = pos - lineStart + std::string("\"camera\": ").size() + camera.find(needle) + 1;
  return "camera.json:" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

}  // namespace

TEST_CASE("an unknown shot kind and a shot shorter than a frame are located errors", "[direction][scene]") {
  const std::string unknown = R"({"direction": "auto", "shots": ["establishing", "dolly-zoom"]})";
  CHECK_THAT(cameraError(unknown), Catch::Contains(at(unknown, "\"dolly") +
                                                   "stage.camera.shots[1]: expected one of 'establishing', "
                                                   "'over-the-shoulder', 'closer', 'reaction', found 'dolly-zoom'"));
  const std::string tooShort = R"({"direction": "auto", "minShot": 0.01})";
  CHECK_THAT(cameraError(tooShort), Catch::Contains(at(tooShort, "0.01") +
                                                    "stage.camera.minShot: expected a shot length in seconds from one "
                                                    "frame (0.03333 s at 30 fps) to 60, found 0.01"));
  CHECK_THAT(cameraError(R"({"direction": "auto", "minReactionShot": 0})"), Catch::Contains("stage.camera.minReactionShot"));
  CHECK_THAT(cameraError(R"({"direction": "sideways"})"), Catch::Contains("stage.camera.direction: expected one of 'fixed', 'auto'"));
  CHECK_THAT(cameraError(R"({"direction": "auto", "shots": []})"), Catch::Contains("stage.camera.shots: expected a non-empty array"));
  CHECK_THAT(cameraError(R"({"direction": "auto", "position": [0, 1, 2]})"), Catch::Contains("unknown field 'position'"));
  CHECK_THAT(cameraError(R"({"direction": "fixed", "position": [0, 1, 2]})"), Catch::Contains("also needs a 'target'"));
  CHECK(cameraError(R"({"direction": "fixed"})") == "no error");
  CHECK(cameraError(R"({"position": [0, 1.6, 3], "target": [0, 1.4, 0], "fov": 35})") == "no error");
}

TEST_CASE("a fixed camera inside a figure is a located error and writes no shots.json", "[direction]") {
  const auto dir = test::copyOfBankRun("direction-camera-inside");
  // At Gilbert's chest.
  const auto scene = test::sceneWithCamera("scenes/bank.json", R"({"position": [-0.6, 1.3, 0.02], "target": [0.6, 1.4, 0]})", dir);
  const auto r = test::animconvIn("direct " + scene.string(), dir);
  INFO(r.output);
  CHECK(r.exitCode == 2);
  CHECK_THAT(r.output, Catch::Contains("stage.camera.position: the camera at [-0.6, 1.3, 0.02] is inside Gilbert's figure"));
  CHECK_THAT(r.output, Catch::Matches("(.|\n)*bank\\.json:[0-9]+:[0-9]+: stage\\.camera\\.position(.|\n)*"));
  CHECK_FALSE(std::filesystem::exists(dir / "shots.json"));
}

TEST_CASE("shots.json's reader names the file, line, column and field of a bad value", "[direction]") {
  auto error = [](const std::string& text) {
    try {
      direction::parseShotsText(text, "shots.json");
    } catch (const Error& e) {
      CHECK(e.isInputError());
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = R"({"scene": "bank", "animation": "x", "direction": "auto", "fps": 30, "frameCount": 60, "aspect": 1.7,
 "shots": [)";
  const std::string shot0 = R"({"first": 0, "last": 29, "kind": "establishing", "position": [0, 1.7, 3], "target": [0, 1.3, 0], "fov": 28})";
  CHECK(error(head + shot0 + R"(, {"first": 30, "last": 59, "kind": "closer", "position": [1, 1.6, 1], "target": [0, 1.5, 0], "fov": 24}]})") == "no error");
  CHECK_THAT(error(head + shot0 + R"(, {"first": 31, "last": 59, "kind": "closer", "position": [1, 1.6, 1], "target": [0, 1.5, 0], "fov": 24}]})"),
             Catch::Contains("shots[1].first: expected frame 30: shots follow one another without gap or overlap"));
  CHECK_THAT(error(head + shot0 + R"(, {"first": 30, "last": 59, "kind": "zoom", "position": [1, 1.6, 1], "target": [0, 1.5, 0], "fov": 24}]})"),
             Catch::Contains("shots[1].kind: expected one of"));
  CHECK_THAT(error(head + shot0 + "]}"), Catch::Contains("shots.json:2:11: shots: the shots end at frame 29; expected them to cover frames 0 to 59"));
  CHECK_THAT(error(head + R"({"first": 0, "last": 59, "kind": "fixed", "position": [0, 1, 2], "target": [0, 1, 2], "fov": 30}]})"),
             Catch::Contains("shots[0].target: expected a target apart from the camera's position"));
  CHECK_THAT(error(head + R"({"first": 0, "last": 59, "kind": "fixed", "position": [0, 1, 2], "target": [0, 1, 0]}]})"),
             Catch::Contains("shots[0]: missing required field 'fov'"));
  CHECK_THROWS_WITH(direction::readShots("no/such/shots.json"), Catch::Contains("run 'animconv direct' first"));
}
