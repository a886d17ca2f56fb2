// A models/ file damaged by hand, one class of damage at a time: a key removed, a key added, a
// value of the wrong type, a value out of range, a name that points at nothing. `animconv
// check` (with ANIMCONV_MODELS at a damaged copy of models/) and the stage that reads the file
// exit 2 with one line, file:line:column: json.path: what was expected, and the run folder is
// left as it was. figures.json is read by animconv-make-models alone, which is run on it.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
#include <regex>

#include "test_support.h"

using namespace animconv;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // the file's own order, so a located line is a real file's

namespace {

constexpr const char* kScene = "scenes/bank.json";

struct Damage {
  const char* what;
  std::function<void(Json&)> edit;
  std::string expected;     // a regular expression for the error after "file:L:C: "
  std::string locatedIn{};  // where the error points when not the damaged file: another file of the
                            // copy of models/, or the scene
};

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

test::CommandResult animconvWith(const fs::path& models, const std::string& args) {
  return test::runCommand("ANIMCONV_MODELS=" + quoted(models) + " " + test::animconvBinary() + " " + args);
}

// The JSON files of models/ in a fresh folder (the figure models are found in ./models).
fs::path modelsCopy(const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator("models"))
    if (e.path().extension() == ".json") fs::copy_file(e.path(), dir / e.path().filename());
  return dir;
}

// A run folder of the bank scene after `stages`, made with the committed models.
fs::path preparedFolder(const std::string& name, const std::vector<std::string>& stages) {
  const fs::path dir = test::scratchDir(name);
  for (const auto& stage : stages) {
    const auto r = test::runCommand(test::animconvBinary() + " " + stage + " " + kScene + " --quiet --out " + quoted(dir));
    INFO(stage << ": " << r.output);
    REQUIRE(r.exitCode == 0);
  }
  return dir;
}

void damage(const fs::path& file, const std::function<void(Json&)>& edit) {
  Json j;
  {
    std::ifstream in(file);
    j = Json::parse(in);
  }
  edit(j);
  std::ofstream(file, std::ios::trunc) << j.dump(2) << "\n";
}

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

void checkOneLocatedLine(const test::CommandResult& r, const std::string& program, const fs::path& file,
                         const std::string& expected) {
  INFO(r.output);
  CHECK(r.exitCode == 2);
  CHECK(std::regex_search(r.output, std::regex("^" + program + ": " + std::regex_replace(file.string(), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                                               ":[0-9]+:[0-9]+: " + expected)));
  CHECK(lines(r.output) == 1);
}

// Each damage on a fresh copy of models/: check, then `stage` on a copy of `prepared`, each
// exits 2 with the expected located line; the run folder keeps every byte it had.
void checkDamages(const std::string& file, const std::string& stage, const fs::path& prepared,
                  const std::vector<Damage>& damages) {
  int n = 0;
  for (const Damage& d : damages) {
    INFO(file << ", " << d.what);
    const fs::path base = prepared.parent_path() / (prepared.filename().string() + "-" + std::to_string(n++));
    const fs::path models = modelsCopy(base / "models");
    damage(models / file, d.edit);
    const fs::path located = d.locatedIn.empty()            ? models / file
                             : d.locatedIn == kScene       ? fs::path(kScene)
                                                           : models / d.locatedIn;
    checkOneLocatedLine(animconvWith(models, std::string("check ") + kScene), "animconv", located, d.expected);
    if (stage.empty()) continue;
    const fs::path run = base / "run";
    fs::copy(prepared, run, fs::copy_options::recursive);
    const test::FolderContents before = test::folderContents(run);
    checkOneLocatedLine(animconvWith(models, stage + " " + kScene + " --quiet --out " + quoted(run)), "animconv",
                        located, d.expected);
    CHECK(test::folderChanges(before, test::folderContents(run)).empty());
  }
}

}  // namespace

TEST_CASE("a damaged gestures.json: check and behave exit 2 at the place and write nothing") {
  checkDamages("gestures.json", "behave", preparedFolder("models-gestures", {"plan", "say", "speak"}),
               {{"missing key", [](Json& j) { j["gestures"]["check"].erase("type"); },
                 R"(gestures\.check: missing required field 'type')"},
                {"unknown key", [](Json& j) { j["gestures"]["check"]["speed"] = 2; },
                 R"(gestures\.check\.speed: unknown field 'speed')"},
                {"wrong type", [](Json& j) { j["gestures"]["check"]["strokeDuration"] = "slow"; },
                 R"(gestures\.check\.strokeDuration: expected a number, found a string)"},
                {"out of range", [](Json& j) { j["gestures"]["check"]["strokePeak"] = 2; },
                 R"(gestures\.check\.strokePeak: expected a number from 0 to 1, found 2)"},
                {"a handshape handshapes.json lacks",
                 [](Json& j) { j["gestures"]["check"]["trajectory"][0]["right"]["handshape"] = "claw"; },
                 R"(gestures\.check\.trajectory\[0\]\.right\.handshape: expected one of .*'relaxed'.*, found 'claw')"}});
}

TEST_CASE("a damaged handshapes.json: check and animate exit 2 at the place and write nothing") {
  checkDamages("handshapes.json", "animate", preparedFolder("models-handshapes", {"plan", "say", "speak", "behave"}),
               {{"missing key", [](Json& j) { j["shapes"]["fist"].erase("index"); },
                 R"(shapes\.fist: missing required field 'index')"},
                {"unknown key", [](Json& j) { j["shapes"]["fist"]["wrist"] = Json::object(); },
                 R"(shapes\.fist\.wrist: unknown field 'wrist')"},
                {"wrong type", [](Json& j) { j["shapes"]["fist"]["index"]["mcp"] = "bent"; },
                 R"(shapes\.fist\.index\.mcp: expected a number, found a string)"},
                {"out of range", [](Json& j) { j["shapes"]["fist"]["index"]["mcp"] = 400; },
                 R"(shapes\.fist\.index\.mcp: expected a number from -90 to 120, found 400)"},
                {"a neutral shape it lacks", [](Json& j) { j["neutral"] = "claw"; },
                 R"(neutral: expected the name of a shape in 'shapes')"}});
}

TEST_CASE("handshapes.json without a shape gestures.json uses: check exits 2 at the gesture") {
  // The cross-reference runs from gestures.json into handshapes.json: the error is the gesture's.
  checkDamages("handshapes.json", "", preparedFolder("models-handshapes-used", {}),
               {{"the pen removed", [](Json& j) { j["shapes"].erase("pen"); },
                 R"(gestures\.[a-z-]+\.trajectory\[[0-9]+\]\.(left|right)\.handshape: expected one of .*, found 'pen')",
                 "gestures.json"}});
}

TEST_CASE("a damaged motion-limits.json: check and behave exit 2 at the place and write nothing") {
  checkDamages("motion-limits.json", "behave", preparedFolder("models-motion-limits", {"plan", "say", "speak"}),
               {{"missing key", [](Json& j) { j["rest"].erase("left"); }, R"(rest: missing required field 'left')"},
                {"unknown key", [](Json& j) { j["gravity"] = 9.8; }, R"(gravity: unknown field 'gravity')"},
                {"wrong type", [](Json& j) { j["handSpeed"] = "fast"; }, R"(handSpeed: expected a number, found a string)"},
                {"out of range", [](Json& j) { j["handSpeed"] = 100; },
                 R"(handSpeed: expected a number from 0\.05 to 20, found 100)"},
                {"a rest handshape handshapes.json lacks", [](Json& j) { j["rest"]["left"]["handshape"] = "claw"; },
                 R"(rest\.left\.handshape: expected one of .*'relaxed'.*, found 'claw')"}});
}

TEST_CASE("a damaged visemes.json: check and behave exit 2 at the place and write nothing") {
  checkDamages("visemes.json", "behave", preparedFolder("models-visemes", {"plan", "say", "speak"}),
               {{"missing key", [](Json& j) { j["phonemes"]["aa"].erase("viseme"); },
                 R"(phonemes\.aa: missing required field 'viseme')"},
                {"unknown key", [](Json& j) { j["visemes"]["A"]["color"] = "red"; },
                 R"(visemes\.A\.color: unknown field 'color')"},
                {"wrong type", [](Json& j) { j["visemes"]["A"]["openness"] = "wide"; },
                 R"(visemes\.A\.openness: expected a number, found a string)"},
                {"out of range", [](Json& j) { j["visemes"]["C"]["openness"] = 2; },
                 R"(visemes\.C\.openness: expected a number from 0 to 1, found 2)"},
                {"a viseme it lacks", [](Json& j) { j["phonemes"]["aa"]["viseme"] = "Q"; },
                 R"(phonemes\.aa\.viseme: expected one of .*, found 'Q')"},
                {"a phone the voice speaks removed", [](Json& j) { j["phonemes"].erase("aa"); },
                 R"(phonemes: no viseme for the radio phoneme 'aa')"}});
}

TEST_CASE("a damaged gaze-defaults.json: check and behave exit 2 at the place and write nothing") {
  checkDamages("gaze-defaults.json", "behave", preparedFolder("models-gaze-defaults", {"plan", "say", "speak"}),
               {{"missing key", [](Json& j) { j["bystanders"].erase("looksAtSpeaker"); },
                 R"(bystanders: missing required field 'looksAtSpeaker')"},
                {"unknown key", [](Json& j) { j["roles"]["teller"]["mood"] = "calm"; },
                 R"(roles\.teller\.mood: unknown field 'mood')"},
                {"wrong type", [](Json& j) { j["roles"]["teller"]["floorShare"] = "half"; },
                 R"(roles\.teller\.floorShare: expected a number, found a string)"},
                {"out of range", [](Json& j) { j["bystanders"]["backChannel"] = 1.5; },
                 R"(bystanders\.backChannel: expected a number from 0 to 1, found 1\.5)"},
                {"a role the scene's agent has removed", [](Json& j) { j["roles"].erase("teller"); },
                 R"(agents\[0\]\.role: no gaze table for the role 'teller')", kScene}});
}

TEST_CASE("a damaged voices.json: check and speak exit 2 at the place and write nothing") {
  checkDamages("voices.json", "speak", preparedFolder("models-voices", {"plan", "say"}),
               {{"missing key", [](Json& j) { j["voices"]["lp_diphone"].erase("f0Std"); },
                 R"(voices\.lp_diphone: expected both 'f0Mean' and 'f0Std', or neither)"},
                {"unknown key", [](Json& j) { j["voices"]["pc_diphone"]["rate"] = 1.2; },
                 R"(voices\.pc_diphone\.rate: unknown field 'rate')"},
                {"wrong type", [](Json& j) { j["voices"]["pc_diphone"]["f0Mean"] = "low"; },
                 R"(voices\.pc_diphone\.f0Mean: expected a number, found a string)"},
                {"out of range", [](Json& j) { j["voices"]["pc_diphone"]["f0Mean"] = 1000; },
                 R"(voices\.pc_diphone\.f0Mean: expected a number from 40 to 500, found 1000)"}});
}

TEST_CASE("a damaged figures.json: animconv-make-models exits 2 at the place and writes nothing") {
  // Beside animconv's build folder (src/cli/CMakeLists.txt puts animconv at its top).
  const fs::path maker = fs::path(test::animconvBinary()).parent_path() / "src" / "figure" / "animconv-make-models";
  REQUIRE(fs::exists(maker));
  const std::vector<Damage> damages = {
      {"missing key", [](Json& j) { j["figures"]["jack-stout"].erase("height"); },
       R"(figures\.jack-stout: missing required field 'height')"},
      {"unknown key", [](Json& j) { j["figures"]["jack-stout"]["weight"] = 80; },
       R"(figures\.jack-stout\.weight: unknown field 'weight')"},
      {"wrong type", [](Json& j) { j["figures"]["jack-stout"]["girth"] = "wide"; },
       R"(figures\.jack-stout\.girth: expected a number, found a string)"},
      {"out of range", [](Json& j) { j["figures"]["jack-stout"]["height"] = 10; },
       R"(figures\.jack-stout\.height: expected a number from 1\.2 to 2\.3, found 10)"},
      {"a material the figures lack", [](Json& j) { j["figures"]["jack-stout"]["colors"]["cape"] = {1, 0, 0}; },
       R"(figures\.jack-stout\.colors\.cape: expected one of .*'skin'.*, found 'cape')"}};
  const fs::path dir = test::scratchDir("models-figures");
  int n = 0;
  for (const Damage& d : damages) {
    INFO(d.what);
    const fs::path models = modelsCopy(dir / std::to_string(n++));
    damage(models / "figures.json", d.edit);
    const fs::path out = models / "out";
    fs::create_directories(out);
    std::ofstream(out / "jack-tall.glb") << "the model before";
    const test::FolderContents before = test::folderContents(out);
    const auto r = test::runCommand(maker.string() + " --figures " + quoted(models / "figures.json") + " --out " + quoted(out));
    checkOneLocatedLine(r, "animconv-make-models", models / "figures.json", d.expected);
    CHECK(test::folderChanges(before, test::folderContents(out)).empty());
  }
}
