#pragma once
// The scene: two to four agents, their world (what they know and want), the set they stand in
// and how to render it. Loaded and validated from scenes/*.json (scenes/README.md documents the
// format, scenes/scene.schema.json describes it). Every later stage reads only this.
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/json_document.h"
#include "scene/camera.h"
#include "scene/emblem.h"
#include "scene/gaze_table.h"
#include "scene/personality.h"
#include "scene/world.h"

namespace animconv::scene {

using Color = std::array<double, 3>;  // linear RGB, 0..1

struct FigureSpec {
  std::string model;                   // a model in models/, e.g. "jack-tall"
  std::map<std::string, Color> colors; // skin, hair, shirt, trousers, shoes, ...
};

struct Agent {
  std::string name;                    // "Gilbert"
  std::string role;                    // "teller", "customer": selects the gaze tables
  std::string voice;                   // a Festival voice, e.g. "kal_diphone"
  std::string pronoun;                 // "he", "she", "they": how others may refer back to the agent;
                                       // empty: by name only
  FigureSpec figure;
  Personality personality;
  double gestureSpace = 1.0;           // scale of the symbolic gesture space (§4.5)
  Vec3 position{0, 0, 0};              // on the floor, metres; y is up; default: on the group's arc
  std::optional<double> facingDegrees; // about y; default: facing the group's centre (facingPoint)
  std::vector<Emblem> emblems;         // facial emblems given by hand (§4.6)
  std::optional<GazeTable> gaze;       // replaces parts of the role's dyad table (§4.8)
};

// How many agents a scene holds. How far apart they must stand depends on their figures'
// builds, so that is checked with the figures (scene/placement.h, `animconv check` and `run`).
inline constexpr size_t kMinAgents = 2;
inline constexpr size_t kMaxAgents = 4;

// Where agent `index` of `count` stands when the scene gives no position: on a half circle
// open toward the default camera (+z), neighbours 1.2 m apart (the bank scene's spacing), the
// group's centre at the origin. Two agents stand at x = -0.6 and x = 0.6.
Vec3 arcPosition(size_t index, size_t count);

struct Light {
  std::string kind;                    // "key", "fill", "rim"
  Vec3 position{0, 0, 0};
  Color color{1, 1, 1};
  double intensity = 1;
  double radius = 0;                   // area light radius for soft shadows; 0 = point
};

struct Prop {
  std::string kind;                    // "counter", "check", "box", ...
  Vec3 position{0, 0, 0};
  Vec3 size{0.1, 0.1, 0.1};
  Color color{0.5, 0.5, 0.5};
  double rotationDegrees = 0;          // about y
};

struct Stage {
  Color floorColor{0.35, 0.3, 0.25};
  Color wallColor{0.6, 0.62, 0.58};
  double wallDistance = 2.5;           // back wall at z = -wallDistance
  std::vector<Prop> props;             // the counter, the check on it, ...
  Camera camera;                       // fixed, or directed by idioms (scene/camera.h)
  std::vector<Light> lights;           // empty: the default key, fill and rim
};

struct RenderSettings {
  int width = 1280;
  int height = 720;
  double fps = 30;
  int spp = 4;
  int crf = 20;                        // H.264 constant rate factor
};

struct SpeechSettings {
  double turnGap = 0.4;                // silence between turns, seconds
};

struct Scene {
  std::string name;                    // "bank": names render/<name>/
  std::filesystem::path file;          // where it was loaded from
  uint64_t seed = 1;                   // every random stream derives from it (core/rng.h)
  std::string language = "en";         // what the agents speak; the language stage knows which it can
  std::vector<Agent> agents;           // two to four (kMinAgents..kMaxAgents), names unique
  World world;
  Stage stage;
  RenderSettings render;
  SpeechSettings speech;
  std::shared_ptr<const JsonDocument> document;  // the parsed file, for located errors

  const Agent& agent(const std::string& name) const;  // throws Error when unknown
  const Agent* findAgent(const std::string& name) const;
  // The agent that is not `name`, in a scene of two; throws Error in a larger group, where a
  // stage must say whom it means.
  const Agent& other(const std::string& name) const;
  std::vector<const Agent*> others(const std::string& name) const;  // in scene order
  // The point an agent faces unless `facing` says otherwise: the group's centre, taken as the
  // centre of the other agents (the same direction from the agent as the centre of all, and
  // for two agents exactly the other's position).
  Vec3 facingPoint(const std::string& name) const;
  // An Error at the value a JSON pointer names ("/agents/1/voice"), located when the scene
  // came from a file; for the checks of later stages (an uninstalled voice).
  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const;
};

// Loads and validates; every problem is an Error naming file:line:column and JSON path.
Scene loadScene(const std::filesystem::path& path);
Scene loadSceneText(std::string text, std::string fileName);

}  // namespace animconv::scene
