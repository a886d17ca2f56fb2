// A stage file damaged by hand, one class of damage at a time: a key removed, a key added, a
// value of the wrong type, a value out of range or outside the contract's words, a name or
// index that points at nothing. The stage that reads it exits 2 with one line,
// file:line:column: json.path: what was expected, and leaves the run folder as it was; it
// never runs on with part of its input gone.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "bank_clip.h"

using namespace animconv;
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

struct Damage {
  const char* what;
  std::function<void(Json&)> edit;
  std::string expected;  // a regular expression the one error line must match
};

// A run folder of the bank scene after `stages`.
fs::path preparedFolder(const std::string& name, const std::vector<std::string>& stages) {
  const fs::path dir = test::scratchDir(name);
  for (const auto& stage : stages) {
    const auto r = test::animconv(stage + " " + test::kBankScene + " --quiet", dir);
    INFO(stage << ": " << r.output);
    REQUIRE(r.exitCode == 0);
  }
  return dir;
}

Json readJson(const fs::path& file) {
  std::ifstream in(file);
  return Json::parse(in);
}

// Writes as the stages write (core/json_io.cpp), so lines and columns are those of a real file.
void writeJson(const fs::path& file, const Json& j) {
  std::ofstream out(file, std::ios::trunc);
  out << j.dump(2) << "\n";
}

size_t lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

// Each damage on a fresh copy of `prepared`: `stage` exits 2 with the expected located line and
// the folder keeps every byte it had, the damaged file included.
void checkDamages(const fs::path& prepared, const std::string& file, const std::string& stage,
                  const std::vector<Damage>& damages) {
  int n = 0;
  for (const Damage& d : damages) {
    INFO(file << ", " << d.what);
    const fs::path dir = prepared.parent_path() / (prepared.filename().string() + "-damage-" + std::to_string(n++));
    fs::remove_all(dir);
    fs::copy(prepared, dir, fs::copy_options::recursive);
    Json j = readJson(dir / file);
    d.edit(j);
    writeJson(dir / file, j);
    const test::FolderContents before = test::folderContents(dir);
    const auto r = test::animconv(stage + " " + test::kBankScene + " --quiet", dir);
    INFO(r.output);
    CHECK(r.exitCode == 2);
    CHECK(std::regex_search(r.output, std::regex("^animconv: " + (dir / file).string() + ":[0-9]+:[0-9]+: " + d.expected)));
    CHECK(lines(r.output) == 1);
    CHECK(test::folderChanges(before, test::folderContents(dir)).empty());
  }
}

}  // namespace

TEST_CASE("a damaged dialogue.json: say exits 2 at the place and writes nothing") {
  const fs::path dir = preparedFolder("damaged-dialogue", {"plan"});
  checkDamages(dir, "dialogue.json", "say",
               {{"missing key", [](Json& j) { j["turns"][1].erase("speaker"); },
                 R"(turns\[1\]: missing required field 'speaker')"},
                {"unknown key", [](Json& j) { j["turns"][0]["tone"] = "rude"; },
                 R"(turns\[0\]\.tone: unknown field 'tone')"},
                {"wrong type", [](Json& j) { j["turns"][0]["index"] = "zero"; },
                 R"(turns\[0\]\.index: expected a whole number)"},
                {"outside the acts", [](Json& j) { j["turns"][2]["act"] = "shout"; },
                 R"(turns\[2\]\.act: expected one of 'ask', .*found 'shout')"},
                {"speaker not an agent", [](Json& j) { j["turns"][0]["speaker"] = "Fred"; },
                 R"(turns\[0\]\.speaker: .*Fred)"},
                {"event after no turn", [](Json& j) { j["events"][0]["afterTurn"] = 400; },
                 R"(events\[0\]\.afterTurn: expected -1 \(before the first turn\) or a turn's index)"}});
}

TEST_CASE("a damaged utterances.json: speak exits 2 at the place and writes nothing") {
  const fs::path dir = preparedFolder("damaged-utterances", {"plan", "say"});
  checkDamages(dir, "utterances.json", "speak",
               {{"missing key", [](Json& j) { j["turns"][2].erase("phrases"); },
                 R"(turns\[2\]: missing required field 'phrases')"},
                {"unknown key", [](Json& j) { j["turns"][0]["volume"] = 1; },
                 R"(turns\[0\]\.volume: unknown field 'volume')"},
                {"wrong type", [](Json& j) { j["turns"][0]["phrases"][0]["words"][0]["focus"] = "yes"; },
                 R"(turns\[0\]\.phrases\[0\]\.words\[0\]\.focus: expected true or false)"},
                {"nucleus out of range", [](Json& j) { j["turns"][1]["phrases"][0]["nucleus"] = 99; },
                 R"(turns\[1\]\.phrases\[0\]\.nucleus: expected a whole number from -1 to)"},
                {"an accent ToBI lacks", [](Json& j) { j["turns"][0]["phrases"][0]["words"][0]["accent"] = "H**"; },
                 R"(turns\[0\]\.phrases\[0\]\.words\[0\]\.accent: expected one of 'H\*', .*found 'H\*\*')"},
                {"addressee not an agent", [](Json& j) { j["turns"][3]["addressee"] = "Nobody"; },
                 R"(turns\[3\]\.addressee: .*Nobody)"}});
}

TEST_CASE("a damaged speech.json: behave exits 2 at the place and writes nothing") {
  const fs::path dir = preparedFolder("damaged-speech", {"plan", "say", "speak"});
  checkDamages(dir, "speech.json", "behave",
               {{"a turn's phrases removed", [](Json& j) { j["turns"][1].erase("phrases"); },
                 R"(turns\[1\]: missing required field 'phrases')"},
                {"unknown key", [](Json& j) { j["loudness"] = 3; }, R"(loudness: unknown field 'loudness')"},
                {"wrong type", [](Json& j) { j["turns"][0]["phrases"][0]["words"][0]["start"] = "early"; },
                 R"(turns\[0\]\.phrases\[0\]\.words\[0\]\.start: expected a number)"},
                {"a time past the clip", [](Json& j) { j["turns"][2]["end"] = 1e6; },
                 R"(turns\[2\]\.end: expected a time within the speech's duration)"},
                {"a pause after no turn", [](Json& j) { j["pauses"][0]["turn"] = 40; },
                 R"(pauses\[0\]\.turn: expected a whole number from -1 to)"},
                {"a WAV outside the folder", [](Json& j) { j["turns"][0]["wav"] = "../turn-00.wav"; },
                 R"(turns\[0\]\.wav: expected the name of a \.wav file beside speech\.json)"},
                {"speaker not an agent", [](Json& j) { j["turns"][0]["speaker"] = "Fred"; },
                 R"(turns\[0\]\.speaker: .*Fred)"}});
}

TEST_CASE("a damaged score.json: animate exits 2 at the place and writes nothing") {
  const fs::path dir = preparedFolder("damaged-score", {"plan", "say", "speak", "behave"});
  checkDamages(dir, "score.json", "animate",
               {{"missing key", [](Json& j) { j["agents"][0].erase("gestures"); },
                 R"(agents\[0\]: missing required field 'gestures')"},
                {"unknown key", [](Json& j) { j["agents"][1]["mood"] = "happy"; },
                 R"(agents\[1\]\.mood: unknown field 'mood')"},
                {"wrong type", [](Json& j) { j["fps"] = "thirty"; }, R"(fps: expected a number)"},
                {"an amount above 1", [](Json& j) { j["agents"][0]["face"][0]["amount"] = 3; },
                 R"(agents\[0\]\.face\[0\]\.amount: expected a number from 0 to 1)"},
                {"a handshape models/ lacks",
                 [](Json& j) { j["agents"][0]["gestures"][0]["trajectory"][0]["right"]["handshape"] = "claw"; },
                 R"(agents\[0\]\.gestures\[0\]\.trajectory\[0\]\.right\.handshape: expected one of .*found 'claw')"},
                {"an agent the scene lacks", [](Json& j) { j["agents"][1]["agent"] = "Fred"; },
                 R"(agents\[1\]\.agent: .*Fred)"}});
}

TEST_CASE("a damaged shots.json: render exits 2 at the place and writes nothing") {
  const fs::path dir = preparedFolder("damaged-shots", {"plan", "say", "speak", "behave", "animate", "direct"});
  checkDamages(dir, "shots.json", "render --resolution 32x18 --spp 1 --frames 0:1",
               {{"missing key", [](Json& j) { j["shots"][1].erase("kind"); },
                 R"(shots\[1\]: missing required field 'kind')"},
                {"unknown key", [](Json& j) { j["shots"][0]["lens"] = 50; },
                 R"(shots\[0\]\.lens: unknown field 'lens')"},
                {"wrong type", [](Json& j) { j["shots"][2]["fov"] = "wide"; },
                 R"(shots\[2\]\.fov: expected a number)"},
                {"a kind the idioms lack", [](Json& j) { j["shots"][1]["kind"] = "dolly"; },
                 R"(shots\[1\]\.kind: expected one of 'establishing', .*found 'dolly')"},
                {"a gap between shots", [](Json& j) { j["shots"][3]["first"] = j["shots"][3]["first"].get<int>() + 5; },
                 R"(shots\[3\]\.first: expected frame [0-9]+: shots follow one another without gap or overlap)"},
                {"a subject the scene lacks", [](Json& j) { j["shots"][1]["subject"] = "Fred"; },
                 R"(shots\[1\]\.subject: expected an agent of scene 'bank', found 'Fred')"},
                {"fewer frames than the shots", [](Json& j) { j["frameCount"] = 10; },
                 R"(shots\[0\]\.last: expected a whole number from 0 to 9)"}});
}
