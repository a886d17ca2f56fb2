#include "bank_run.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include <glm/geometric.hpp>

#include "core/atomic_file.h"
#include "core/rng.h"
#include "render/camera.h"

namespace animconv::test {

namespace {

std::filesystem::path sharedBase() {
  const char* out = std::getenv("ANIMCONV_TEST_OUT");
  const char* bin = std::getenv("ANIMCONV_BIN");
  return out ? std::filesystem::path(out)
             : bin ? std::filesystem::path(bin).parent_path() / "test-out" : std::filesystem::temp_directory_path();
}

std::string stampOf() {
  const auto bin = std::filesystem::path(animconvBinary());
  const auto when = std::filesystem::last_write_time(bin).time_since_epoch().count();
  return fmt::format("{} {} {} {:016x}\n", bin.string(), std::filesystem::file_size(bin), when,
                     hashName(readFile("scenes/bank.json")));
}

}  // namespace

CommandResult animconvIn(const std::string& args, const std::filesystem::path& out) {
  return runCommand(animconvBinary() + " " + args + " --out '" + out.string() + "'");
}

const BankRun& bankRun() {
  static const BankRun run = [] {
    const auto base = sharedBase();
    std::filesystem::create_directories(base);
    const int lock = ::open((base / "direction-bank.lock").c_str(), O_CREAT | O_RDWR, 0644);
    REQUIRE(lock >= 0);
    ::flock(lock, LOCK_EX);
    BankRun r;
    r.dir = base / "direction-bank";
    const std::string stamp = stampOf();
    const auto stampFile = r.dir / "stamp.txt";
    if (!std::filesystem::exists(stampFile) || readFile(stampFile) != stamp) {
      std::filesystem::remove_all(r.dir);
      for (const char* stage : {"plan", "say", "speak", "behave", "animate", "direct"}) {
        const auto res = animconvIn(std::string(stage) + " scenes/bank.json --quiet", r.dir);
        INFO(stage << ": " << res.output);
        REQUIRE(res.exitCode == 0);
      }
      writeFileAtomic(stampFile, stamp);
    }
    ::flock(lock, LOCK_UN);
    ::close(lock);
    r.timeline = speech::readTimeline(r.dir / "speech.json");
    r.score = behavior::readScore(r.dir / "score.json");
    r.shots = direction::readShots(r.dir / "shots.json");
    return r;
  }();
  return run;
}

glm::dvec3 onFilm(const direction::Shot& shot, double aspect, glm::dvec3 p) {
  const render::CameraRig c = render::cameraOf(shot, static_cast<float>(aspect));
  const glm::dvec3 q = p - glm::dvec3(c.eye);
  const double z = glm::dot(q, glm::dvec3(c.forward));
  return {glm::dot(q, glm::dvec3(c.right)) / (z * c.tanHalfFov * c.aspect), glm::dot(q, glm::dvec3(c.up)) / (z * c.tanHalfFov), z};
}

std::filesystem::path sceneWithCamera(const std::filesystem::path& scene, const std::string& cameraJson,
                                      const std::filesystem::path& dir) {
  nlohmann::json j = nlohmann::json::parse(readFile(scene));
  j["stage"]["camera"] = nlohmann::json::parse(cameraJson);
  const auto path = dir / scene.filename();
  writeFileAtomic(path, j.dump(2) + "\n");
  return path;
}

std::filesystem::path copyOfBankRun(const std::string& name) {
  const BankRun& run = bankRun();
  const auto dir = scratchDir(name);
  for (const char* file : {"speech.json", "score.json", "animation.glb"})
    std::filesystem::copy_file(run.dir / file, dir / file);
  return dir;
}

std::filesystem::path copyOfDirectedBankRun(const std::string& name) {
  const auto dir = copyOfBankRun(name);
  std::filesystem::copy_file(bankRun().dir / "shots.json", dir / "shots.json");
  return dir;
}

}  // namespace animconv::test
