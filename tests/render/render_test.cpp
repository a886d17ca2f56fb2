// The renderer on a synthetic animation.glb (synthetic_clip.h) in the bank scene's set:
// loading, the pose per frame, determinism across thread counts, resuming, EXR output and
// bad input. Everything traces real rays with Embree.
#include <catch2/catch.hpp>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "figure/mesh.h"
#include "render/animation_clip.h"
#include "render/image_io.h"
#include "render/integrator.h"
#include "render/lights.h"
#include "render/clip_frames.h"
#include "render/render_animation.h"
#include "render/set_layer.h"
#include "scene/scene.h"
#include "synthetic_clip.h"
#include "test_support.h"

using namespace animconv;
using namespace animconv::render;

namespace {

RenderJob smallJob(const scene::Scene& scene, const std::filesystem::path& dir, int threads) {
  RenderJob job;
  job.scene = &scene;
  job.animation = dir / "animation.glb";
  job.shots = dir / "shots.json";
  job.framesDir = dir / "frames";
  job.width = 96;
  job.height = 54;
  job.spp = 4;
  job.threads = threads;
  job.quiet = true;
  return job;
}

}  // namespace

TEST_CASE("a synthetic animation.glb loads with its nodes, morph targets and keys", "[render]") {
  auto dir = test::scratchDir("render-load");
  test::writeSyntheticClip(dir / "animation.glb");
  const AnimationClip clip = AnimationClip::load(dir / "animation.glb");
  CHECK(clip.frameCount == 6);
  CHECK(clip.fps == 30);
  CHECK(clip.hash == "synthetic-0001");
  CHECK(clip.sceneName == "bank");
  CHECK(clip.channels.size() == 3);
  int skull = -1, shoulder = -1;
  for (size_t i = 0; i < clip.nodes.size(); ++i) {
    if (clip.nodes[i].name == "Gilbert/skullbase") skull = static_cast<int>(i);
    if (clip.nodes[i].name == "Gilbert/r_shoulder") shoulder = static_cast<int>(i);
  }
  REQUIRE(skull >= 0);
  REQUIRE(shoulder >= 0);
  const FramePose first = clip.pose(0), last = clip.pose(5);
  CHECK(first.weights[static_cast<size_t>(skull)][0] == Approx(0.0f));
  CHECK(last.weights[static_cast<size_t>(skull)][0] == Approx(1.0f));
  // The skull hangs below Gilbert's top node: it sits at his place on the stage, 1.6 m up.
  const glm::vec3 head = glm::vec3(first.world[static_cast<size_t>(skull)][3]);
  CHECK(head.x == Approx(-0.6f).margin(1e-5));
  CHECK(head.y == Approx(1.6f).margin(1e-5));
  // The arm turns over the clip: its node's axes differ between the first and last frame.
  const glm::vec3 armDown0 = glm::vec3(first.world[static_cast<size_t>(shoulder)] * glm::vec4(0, -1, 0, 0));
  const glm::vec3 armDown5 = glm::vec3(last.world[static_cast<size_t>(shoulder)] * glm::vec4(0, -1, 0, 0));
  CHECK(glm::dot(armDown0, armDown5) == Approx(std::cos(glm::radians(60.0f))).margin(1e-4));
}

TEST_CASE("a face is blended from the targets that move it: at rest it keeps its own normals, and a mesh they "
          "leave alone keeps its shape",
          "[render]") {
  auto dir = test::scratchDir("render-blend");
  test::writeSyntheticClip(dir / "animation.glb");
  AnimationClip clip = AnimationClip::load(dir / "animation.glb");
  int head = -1;
  for (size_t i = 0; i < clip.nodes.size(); ++i)
    if (clip.nodes[i].name == "Gilbert/skullbase") head = static_cast<int>(i);
  REQUIRE(head >= 0);
  ClipMesh& face = clip.meshes[static_cast<size_t>(clip.nodes[static_cast<size_t>(head)].mesh)];
  REQUIRE(face.targetCount == 1);
  // A second part of the head (as the hair is) that the jaw's target leaves where it is.
  Mesh still = face.primitives.front();
  for (auto& p : still.positions) p += glm::vec3(0.0f, 0.3f, 0.0f);
  for (auto& t : still.targets) t.positionDeltas.assign(still.positions.size(), glm::vec3(0.0f));
  face.primitives.push_back(still);
  // The sphere's own normals are not the smooth normals of its triangles, so a face that
  // recomputed them would show it.
  const std::vector<glm::vec3> smooth = figure::smoothNormals(still.positions, still.indices);
  float most = 0.0f;
  for (size_t v = 0; v < smooth.size(); ++v) most = std::max(most, glm::length(smooth[v] - still.normals[v]));
  REQUIRE(most > 1e-3f);

  RenderScene world(clip, {});
  for (int64_t frame : {int64_t{0}, clip.frameCount - 1, int64_t{0}}) {
    world.update(clip.pose(frame));
    const glm::mat4 toWorld = clip.pose(frame).world[static_cast<size_t>(head)];
    const glm::mat3 normalToWorld = glm::transpose(glm::inverse(glm::mat3(toWorld)));
    int seen = 0;
    world.forEachWorldMesh([&](const Mesh& mesh, const std::vector<glm::vec3>& positions,
                               const std::vector<glm::vec3>& normals, bool) {
      if (mesh.targets.empty() || positions.front().x > 0.0f) return;  // George stands at x = +0.6
      const bool moved = mesh.positions.front() != still.positions.front();
      const bool atRest = frame == 0 || !moved;  // the jaw's weight is 0 at frame 0
      ++seen;
      INFO("frame " << frame << (moved ? ", the face" : ", the still part"));
      size_t differ = 0;
      for (size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec3 p(toWorld * glm::vec4(mesh.positions[v], 1.0f));
        const glm::vec3 n = glm::normalize(normalToWorld * mesh.normals[v]);
        if (glm::length(positions[v] - p) > 1e-6f || glm::length(normals[v] - n) > 1e-6f) ++differ;
      }
      if (atRest) CHECK(differ == 0);
      else CHECK(differ > 0);
    });
    CHECK(seen == 2);
  }
}

TEST_CASE("a frame's bytes are the same for 1, 2 and 16 threads and from run to run", "[render]") {
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  std::string reference;
  for (int threads : {1, 2, 16, 2}) {
    auto dir = test::scratchDir("render-threads-" + std::to_string(threads));
    test::writeSyntheticClip(dir / "animation.glb");
    RenderJob job = smallJob(scene, dir, threads);
    job.frames = {{3, 3}};
    const RenderReport r = renderAnimation(job);
    CHECK(r.rendered == 1);
    const std::string bytes = readFile(framePath(job.framesDir, 3));
    if (reference.empty()) reference = bytes;
    CHECK(bytes == reference);
  }
}

TEST_CASE("the set layer's frames have the expectation of frames traced against the whole scene", "[render]") {
  // The layer lights the still set with many rays of its own and each frame takes off what
  // the figures block; the whole scene sends one ray per light and sample. At 64 samples per
  // pixel (no shadow filter) the two differ only by their grain.
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  std::vector<std::filesystem::path> frames;
  for (bool layer : {true, false}) {
    auto dir = test::scratchDir(layer ? "render-layer-on" : "render-layer-off");
    test::writeSyntheticClip(dir / "animation.glb");
    RenderJob job = smallJob(scene, dir, 2);
    job.spp = 64;
    job.extension = ".exr";  // linear float: no 8-bit rounding between the two
    job.setLayer = layer;
    job.frames = {{5, 5}};
    REQUIRE(renderAnimation(job).rendered == 1);
    frames.push_back(framePath(job.framesDir, 5, ".exr"));
  }
  // Frame 5: the arm has swung and the jaw is open, so figure shadows fall on the set anew.
  OIIO::ImageBuf a(frames[0].string()), b(frames[1].string());
  const auto cmp = OIIO::ImageBufAlgo::compare(a, b, 0.05f, 0.05f);
  INFO("mean error " << cmp.meanerror << ", RMS " << cmp.rms_error << ", " << cmp.nfail << " pixels above 0.05");
  CHECK(cmp.meanerror < 2e-3);
  CHECK(cmp.rms_error < 6e-3);
  CHECK(cmp.nfail < 96 * 54 / 100);
  // What the layer keeps for every sample and pixel fits its budget at 1920x1080 and 4 spp,
  // so frames that large use it too, in shorter spans if their records outgrow the rest.
  FrameSettings big;
  big.width = 1920, big.height = 1080, big.spp = 4;
  CHECK(SetLayer::fixedBytesFor(big) < kSetLayerBudget * 2 / 3);
}

TEST_CASE("a clip rendered in chunks gives the bytes of the clip rendered whole", "[render]") {
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  std::vector<std::string> whole;
  for (const std::vector<std::pair<int64_t, int64_t>>& chunks :
       {std::vector<std::pair<int64_t, int64_t>>{{0, 5}}, {{0, 1}, {2, 5}}, {{0, 3}, {4, 4}, {5, 5}}}) {
    auto dir = test::scratchDir("render-chunks-" + std::to_string(chunks.size()));
    test::writeSyntheticClip(dir / "animation.glb");
    RenderJob job = smallJob(scene, dir, 2);
    for (const auto& chunk : chunks) {
      job.frames = chunk;
      REQUIRE(renderAnimation(job).rendered == chunk.second - chunk.first + 1);
    }
    for (int64_t f = 0; f <= 5; ++f) {
      const std::string bytes = readFile(framePath(job.framesDir, f));
      if (whole.size() <= static_cast<size_t>(f)) whole.push_back(bytes);
      CHECK(bytes == whole[static_cast<size_t>(f)]);
    }
  }
}

TEST_CASE("frames show the motion: consecutive frames of a moving clip differ", "[render]") {
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  auto dir = test::scratchDir("render-motion");
  test::writeSyntheticClip(dir / "animation.glb");
  RenderJob job = smallJob(scene, dir, 2);
  job.frames = {{0, 5}};
  CHECK(renderAnimation(job).rendered == 6);
  OIIO::ImageBuf a(framePath(job.framesDir, 0).string()), b(framePath(job.framesDir, 5).string());
  const auto cmp = OIIO::ImageBufAlgo::compare(a, b, 0.05f, 0.05f);
  CHECK(cmp.nfail > 20);  // the arm swings 60 degrees and the jaw opens
  // The set is lit: the image is neither black nor blown out.
  const auto stats = OIIO::ImageBufAlgo::computePixelStats(a);
  CHECK(stats.avg[0] > 0.1f);
  CHECK(stats.avg[0] < 0.9f);
}

TEST_CASE("a killed render resumes: finished frames of the same animation are skipped", "[render]") {
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  auto dir = test::scratchDir("render-resume");
  test::writeSyntheticClip(dir / "animation.glb");
  RenderJob job = smallJob(scene, dir, 2);
  job.spp = 1;
  job.frames = {{0, 2}};
  CHECK(renderAnimation(job).rendered == 3);
  job.frames = {{0, 5}};
  RenderReport r = renderAnimation(job);
  CHECK(r.skipped == 3);
  CHECK(r.rendered == 3);
  const ImageMetadata meta = readImageMetadata(framePath(job.framesDir, 4));
  CHECK(meta.at("animconv:hash") == "synthetic-0001");
  // A new animation (another hash) renders every frame again.
  test::writeSyntheticClip(dir / "animation.glb", {6, 30, "synthetic-0002", 30});
  r = renderAnimation(job);
  CHECK(r.skipped == 0);
  CHECK(r.rendered == 6);
  // So do other settings (here the samples per pixel).
  job.spp = 2;
  job.frames = {{5, 5}};
  CHECK(renderAnimation(job).rendered == 1);
  // No temporary file is left behind.
  for (const auto& e : std::filesystem::directory_iterator(job.framesDir))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
}

TEST_CASE("a frame can be written as linear half-float EXR", "[render]") {
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  auto dir = test::scratchDir("render-exr");
  test::writeSyntheticClip(dir / "animation.glb");
  RenderJob job = smallJob(scene, dir, 2);
  job.extension = ".exr";
  job.frames = {{1, 1}};
  CHECK(renderAnimation(job).rendered == 1);
  OIIO::ImageBuf exr(framePath(job.framesDir, 1, ".exr").string());
  REQUIRE(exr.init_spec(exr.name(), 0, 0));
  CHECK(exr.spec().format == OIIO::TypeDesc::HALF);
  CHECK(exr.spec().width == 96);
  CHECK(readImageMetadata(framePath(job.framesDir, 1, ".exr")).at("animconv:hash") == "synthetic-0001");
}

TEST_CASE("a missing or malformed animation.glb is one clear input error", "[render]") {
  const scene::Scene scene = scene::loadScene("scenes/bank.json");
  auto dir = test::scratchDir("render-bad");
  RenderJob job = smallJob(scene, dir, 1);
  try {
    renderAnimation(job);
    FAIL("no error for a missing animation.glb");
  } catch (const Error& e) {
    CHECK(e.isInputError());
    CHECK(std::string(e.what()).find("animation.glb") != std::string::npos);
  }
  writeFileAtomic(dir / "animation.glb", "glTF not really");
  CHECK_THROWS_AS(renderAnimation(job), InputError);
  CHECK_FALSE(std::filesystem::exists(job.framesDir / "00000.png"));
  test::writeSyntheticClip(dir / "animation.glb");
  job.frames = {{40, 50}};
  CHECK_THROWS_WITH(renderAnimation(job), Catch::Contains("frames 0 to 5"));
}

TEST_CASE("animconv render writes frames/NNNNN.png from the run folder's animation.glb", "[render][cli]") {
  auto dir = test::scratchDir("render-cli");
  test::writeSyntheticClip(dir / "animation.glb");
  const auto r = test::runCommand(test::animconvBinary() + " render scenes/bank.json --quiet --out " + dir.string() +
                                  " --resolution 64x36 --spp 1 --frames 0:1");
  INFO(r.output);
  CHECK(r.exitCode == 0);
  CHECK(std::filesystem::exists(dir / "frames" / "00000.png"));
  CHECK(std::filesystem::exists(dir / "frames" / "00001.png"));
  CHECK_FALSE(std::filesystem::exists(dir / "frames" / "00002.png"));
  const auto bad = test::runCommand(test::animconvBinary() + " render scenes/bank.json --quiet --out " +
                                    (dir / "nothing-here").string());
  CHECK(bad.exitCode == 2);
}
