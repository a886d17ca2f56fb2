// Groups of three and four agents through the real stages up to direct and render: every
// figure in animation.glb where the scene stands it, every agent inside the establishing and
// the fixed group shots, each other shot's subject inside its frame and its camera on the
// cameras' side of the line between that turn's speaker and addressee, and every figure seen
// in a rendered frame of the fixed group shot.
#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "animation_reading.h"
#include "bank_run.h"
#include "core/atomic_file.h"
#include "direction/line_of_interest.h"
#include "scene/scene.h"
#include "speech/timeline.h"

namespace fs = std::filesystem;
using namespace animconv;

namespace {

struct GroupRun {
  fs::path dir, scene;
  direction::ShotList shots;
};

// The scene through `run --stop-before render` (plan, say, speak, behave, animate, direct).
GroupRun directGroup(const fs::path& scene, const std::string& name) {
  GroupRun r;
  r.dir = test::scratchDir("direction-group-" + name);
  r.scene = scene;
  const auto run = test::animconvIn("run " + scene.string() + " --quiet --stop-before render", r.dir);
  INFO(run.output);
  REQUIRE(run.exitCode == 0);
  r.shots = direction::readShots(r.dir / "shots.json");
  return r;
}

bool onFilmInside(const glm::dvec3& p) { return p.z > 0 && std::abs(p.x) <= 1.0 && std::abs(p.y) <= 1.0; }

// Each agent's eyes, the base of its skull and a point 14 cm above it (the top of the head).
std::vector<glm::dvec3> headPoints(const motion::test::AnimationClip& clip, const std::string& agent, int frame) {
  const glm::dvec3 skull = clip.position(clip.node(agent + "/skullbase"), frame);
  return {clip.position(clip.node(agent + "/l_eyeball_joint"), frame),
          clip.position(clip.node(agent + "/r_eyeball_joint"), frame), skull, skull + glm::dvec3(0, 0.14, 0)};
}

void checkHeadsInside(const GroupRun& run, const scene::Scene& scene) {
  const motion::test::AnimationClip clip(run.dir / "animation.glb");
  for (const auto& shot : run.shots.shots) {
    std::vector<std::string> filmed;
    if (shot.subject.empty()) {
      for (const auto& a : scene.agents) filmed.push_back(a.name);
    } else {
      filmed.push_back(shot.subject);
    }
    for (const int64_t f : {shot.first, (shot.first + shot.last) / 2, shot.last})
      for (const auto& agent : filmed)
        for (const glm::dvec3& p : headPoints(clip, agent, static_cast<int>(f))) {
          const glm::dvec3 film = test::onFilm(shot, run.shots.aspect, p);
          INFO(shot.kind << " shot " << shot.first << "-" << shot.last << " at frame " << f << ": " << agent
                         << "'s head at film (" << film.x << ", " << film.y << ")");
          CHECK(onFilmInside(film));
        }
  }
}

glm::vec3 floorPoint(const scene::Vec3& v) { return {static_cast<float>(v[0]), 0.0f, static_cast<float>(v[2])}; }

}  // namespace

TEST_CASE("a three-agent scene is animated with every figure where the scene stands it, Alice on the third model",
          "[direction][group]") {
  const GroupRun run = directGroup("scenes/bank-manager.json", "bank-manager");
  const scene::Scene scene = scene::loadScene(run.scene);
  const motion::test::AnimationClip clip(run.dir / "animation.glb");
  REQUIRE(scene.agents.size() == 3);
  CHECK(clip.frameCount() == run.shots.frameCount);
  std::map<std::string, double> eyeHeight;
  for (const auto& a : scene.agents) {
    const glm::dvec3 root = clip.position(clip.node(a.name + "/humanoid_root"), 0);
    INFO(a.name << " stands at (" << root.x << ", " << root.z << ")");
    CHECK(std::abs(root.x - a.position[0]) < 0.01);
    CHECK(std::abs(root.z - a.position[2]) < 0.01);
    eyeHeight[a.name] = clip.position(clip.node(a.name + "/l_eyeball_joint"), 0).y;
  }
  // jack-tall 1.86 m, jack-stout 1.70 m, jack-slight 1.62 m.
  CHECK(eyeHeight.at("Gilbert") > eyeHeight.at("George") + 0.1);
  CHECK(eyeHeight.at("George") > eyeHeight.at("Alice") + 0.04);
  // Every figure moves: its head turns with its gaze over the clip.
  for (const auto& a : scene.agents) CHECK(clip.animated(clip.node(a.name + "/skullbase")));
}

TEST_CASE("a three-agent scene is filmed with every agent in its group shots and each subject inside its frame",
          "[direction][group]") {
  const GroupRun run = directGroup("scenes/bank-manager.json", "bank-manager-shots");
  const scene::Scene scene = scene::loadScene(run.scene);
  checkHeadsInside(run, scene);
  std::set<std::string> subjects;
  int sided = 0;
  for (const auto& shot : run.shots.shots) {
    if (!shot.subject.empty()) subjects.insert(shot.subject);
    if (shot.kind == "establishing" || shot.kind == "fixed") continue;
    const float d = direction::distanceOnCameraSide(floorPoint(scene.agent(shot.speaker).position),
                                                    floorPoint(scene.agent(shot.addressee).position),
                                                    floorPoint(shot.position));
    INFO(shot.kind << " shot at frame " << shot.first << " of " << shot.subject << ", " << shot.speaker << " to "
                   << shot.addressee << ": camera " << d << " m on the cameras' side");
    CHECK(d > 0.04f);
    ++sided;
  }
  CHECK(sided >= 3);
  // The manager speaks in this dialogue, so she is filmed on her own as well.
  CHECK(subjects.count("Alice") == 1);
}

TEST_CASE("the default fixed shot of four agents frames them all, and each is seen in the rendered frame",
          "[direction][group][render]") {
  // The pharmacy with one saturated shirt colour per agent, so that the frame says whose
  // figure a pixel shows.
  const std::array<std::array<double, 3>, 4> shirts{{{0.75, 0.06, 0.05}, {0.05, 0.60, 0.06}, {0.06, 0.10, 0.75}, {0.70, 0.62, 0.04}}};
  const fs::path dir = test::scratchDir("direction-group-pharmacy-scene");
  nlohmann::json j = nlohmann::json::parse(readFile("scenes/pharmacy.json"));
  REQUIRE(j.at("agents").size() == 4);
  for (size_t i = 0; i < 4; ++i) j["agents"][i]["figure"]["colors"]["shirt"] = shirts[i];
  j["stage"]["camera"] = nlohmann::json{{"direction", "fixed"}};
  const fs::path scenePath = dir / "pharmacy.json";
  writeFileAtomic(scenePath, j.dump(2) + "\n");
  const GroupRun run = directGroup(scenePath, "pharmacy-fixed");
  const scene::Scene scene = scene::loadScene(scenePath);
  REQUIRE(run.shots.shots.size() == 1);
  CHECK(run.shots.shots[0].kind == "fixed");
  checkHeadsInside(run, scene);

  const auto render = test::animconvIn("render " + scenePath.string() + " --quiet --frames 0:0 --resolution 320x180 --spp 1", run.dir);
  INFO(render.output);
  REQUIRE(render.exitCode == 0);
  OIIO::ImageBuf frame((run.dir / "frames" / "00000.png").string());
  REQUIRE(frame.spec().width == 320);
  const motion::test::AnimationClip clip(run.dir / "animation.glb");
  auto chromaticity = [](std::array<double, 3> c) {
    const double sum = c[0] + c[1] + c[2] + 1e-9;
    return std::array<double, 3>{c[0] / sum, c[1] / sum, c[2] / sum};
  };
  for (size_t i = 0; i < 4; ++i) {
    // The middle of the chest, a little in front of the spine (vt10), on the film.
    const auto& agent = scene.agents[i];
    const glm::dvec3 film = test::onFilm(run.shots.shots[0], run.shots.aspect, clip.position(clip.node(agent.name + "/vt10"), 0));
    REQUIRE(onFilmInside(film));
    const int px = static_cast<int>((film.x + 1) * 0.5 * 320), py = static_cast<int>((1 - film.y) * 0.5 * 180);
    // The saturated pixels around it, by the agent whose shirt colour is nearest.
    std::array<int, 4> nearest{0, 0, 0, 0};
    for (int y = py - 2; y <= py + 2; ++y)
      for (int x = px - 2; x <= px + 2; ++x) {
        std::array<float, 3> rgb{};
        frame.getpixel(x, y, rgb.data(), 3);
        for (float& v : rgb) v = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);  // sRGB to linear
        // Only a saturated pixel is some shirt's: the wall, the floor and the skin are not.
        const float hi = std::max({rgb[0], rgb[1], rgb[2]}), lo = std::min({rgb[0], rgb[1], rgb[2]});
        if (hi <= 0 || (hi - lo) / hi < 0.5f) continue;
        const auto c = chromaticity({rgb[0], rgb[1], rgb[2]});
        size_t best = 0;
        double bestDistance = std::numeric_limits<double>::max();
        for (size_t k = 0; k < 4; ++k) {
          const auto s = chromaticity(shirts[k]);
          const double d = std::hypot(c[0] - s[0], c[1] - s[1], c[2] - s[2]);
          if (d < bestDistance) bestDistance = d, best = k;
        }
        ++nearest[best];
      }
    INFO(agent.name << "'s chest at pixel (" << px << ", " << py << "): nearest shirts " << nearest[0] << " "
                    << nearest[1] << " " << nearest[2] << " " << nearest[3]);
    // Some of the 25 pixels show this agent's shirt, and none another's.
    CHECK(nearest[i] >= 8);
    for (size_t k = 0; k < 4; ++k)
      if (k != i) CHECK(nearest[k] == 0);
  }
}

TEST_CASE("run makes the four-agent pharmacy's clip across a change of speaker, with each speaker named in the subtitles",
          "[direction][group][render]") {
  const fs::path dir = test::scratchDir("direction-group-pharmacy-clip");
  for (const char* stage : {"plan", "say", "speak"}) {
    const auto r = test::animconvIn(std::string(stage) + " scenes/pharmacy.json --quiet", dir);
    INFO(r.output);
    REQUIRE(r.exitCode == 0);
  }
  const speech::Timeline timeline = speech::readTimeline(dir / "speech.json");
  const double fps = scene::loadScene("scenes/pharmacy.json").render.fps;
  // The first change of speaker: from the end of that turn into the next one.
  size_t t = 0;
  while (t + 1 < timeline.turns.size() && timeline.turns[t + 1].speaker == timeline.turns[t].speaker) ++t;
  REQUIRE(t + 1 < timeline.turns.size());
  const auto first = static_cast<int64_t>(timeline.turns[t].end * fps) - 8;
  const auto last = static_cast<int64_t>(timeline.turns[t + 1].start * fps) + 8;
  const auto run = test::animconvIn(
      fmt::format("run scenes/pharmacy.json --quiet --resolution 160x90 --spp 1 --frames {}:{}", first, last), dir);
  INFO(run.output);
  REQUIRE(run.exitCode == 0);
  CHECK(fs::file_size(dir / "pharmacy.mp4") > 1000);
  CHECK(fs::exists(dir / "score.png"));
  const std::string srt = readFile(dir / "pharmacy.srt");
  INFO(srt);
  CHECK(srt.find(timeline.turns[t].speaker + ": ") != std::string::npos);
  CHECK(srt.find(timeline.turns[t + 1].speaker + ": ") != std::string::npos);
}
