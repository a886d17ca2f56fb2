// The one place every stage finds its data files in models/.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>

#include "core/error.h"
#include "core/model_files.h"
#include "test_support.h"

using namespace animconv;

TEST_CASE("model files are found in ANIMCONV_MODELS, then ./models, then beside the scene, else an input error") {
  namespace fs = std::filesystem;
  const fs::path dir = test::scratchDir("core-model-files");
  fs::create_directories(dir / "models");
  fs::create_directories(dir / "scenes");
  std::ofstream(dir / "models" / "only-here.json") << "{}";

  // Run from the repository root: ./models holds the committed files.
  unsetenv("ANIMCONV_MODELS");
  CHECK(findModelFile("", "handshapes.json") == fs::path("models") / "handshapes.json");
  // Not in ./models: the scene's ../models.
  CHECK(fs::equivalent(findModelFile(dir / "scenes" / "x.json", "only-here.json"), dir / "models" / "only-here.json"));
  // $ANIMCONV_MODELS comes first.
  std::ofstream(dir / "models" / "handshapes.json") << "{}";
  setenv("ANIMCONV_MODELS", (dir / "models").c_str(), 1);
  CHECK(fs::equivalent(findModelFile("", "handshapes.json"), dir / "models" / "handshapes.json"));
  unsetenv("ANIMCONV_MODELS");

  try {
    findModelFile(dir / "scenes" / "x.json", "no-such.json");
    FAIL("a missing model file was found");
  } catch (const Error& e) {
    CHECK(e.isInputError());
    CHECK(std::string(e.what()).find("models/no-such.json: not found") != std::string::npos);
  }
}
