#include "scene/scene.h"

#include <cctype>
#include <cmath>
#include <numbers>
#include <set>

#include <fmt/core.h>

#include "core/json_document.h"

namespace animconv::scene {

namespace {

Vec3 parseVec3(const JsonNode& n, double lo = -1e3, double hi = 1e3) {
  if (!n.isArray() || n.size() != 3) n.fail("expected an array of three numbers [x, y, z]");
  return {n.at(0).asNumber(lo, hi), n.at(1).asNumber(lo, hi), n.at(2).asNumber(lo, hi)};
}

Color parseColor(const JsonNode& n) {
  if (!n.isArray() || n.size() != 3) n.fail("expected a colour: three numbers [r, g, b] from 0 to 1");
  return {n.at(0).asNumber(0, 1), n.at(1).asNumber(0, 1), n.at(2).asNumber(0, 1)};
}

FigureSpec parseFigure(const JsonNode& n) {
  n.allowOnly({"model", "colors"});
  FigureSpec f;
  f.model = n["model"].asNonEmptyString();
  if (auto colors = n.find("colors"))
    for (const auto& [part, c] : colors->members()) f.colors[part] = parseColor(c);
  return f;
}

Agent parseAgent(const JsonNode& n) {
  n.allowOnly({"name", "role", "voice", "pronoun", "figure", "personality", "gestureSpace", "position", "facing",
               "emblems", "gaze"});
  Agent a;
  a.name = n["name"].asNonEmptyString();
  a.role = n["role"].asNonEmptyString();
  a.voice = n["voice"].asNonEmptyString();
  if (auto p = n.find("pronoun")) a.pronoun = p->asEnum({"he", "she", "they"});
  a.figure = parseFigure(n["figure"]);
  if (auto p = n.find("personality")) a.personality = Personality::parse(*p);
  a.gestureSpace = n.get("gestureSpace", 1.0, 0.25, 3.0);
  if (auto p = n.find("position")) a.position = parseVec3(*p, -50, 50);
  if (auto f = n.find("facing")) a.facingDegrees = f->asNumber(-360, 360);
  if (auto e = n.find("emblems")) a.emblems = parseEmblems(*e);
  if (auto g = n.find("gaze")) a.gaze = parseGazeTable(*g);
  return a;
}

Light parseLight(const JsonNode& n) {
  n.allowOnly({"kind", "position", "color", "intensity", "radius"});
  Light l;
  l.kind = n["kind"].asEnum({"key", "fill", "rim"});
  l.position = parseVec3(n["position"]);
  if (auto c = n.find("color")) l.color = parseColor(*c);
  l.intensity = n.get("intensity", 1.0, 0.0, 1e4);
  l.radius = n.get("radius", 0.0, 0.0, 10.0);
  return l;
}

Prop parseProp(const JsonNode& n) {
  n.allowOnly({"kind", "position", "size", "color", "rotation"});
  Prop p;
  p.kind = n["kind"].asEnum({"counter", "check", "box", "panel"});
  p.position = parseVec3(n["position"]);
  p.size = parseVec3(n["size"], 0.001, 100);
  if (auto c = n.find("color")) p.color = parseColor(*c);
  p.rotationDegrees = n.get("rotation", 0.0, -360.0, 360.0);
  return p;
}

Stage parseStage(const JsonNode& n) {
  n.allowOnly({"floor", "wall", "props", "camera", "lights"});
  Stage s;
  if (auto f = n.find("floor")) {
    f->allowOnly({"color"});
    s.floorColor = parseColor((*f)["color"]);
  }
  if (auto w = n.find("wall")) {
    w->allowOnly({"color", "distance"});
    if (auto c = w->find("color")) s.wallColor = parseColor(*c);
    s.wallDistance = w->get("distance", 2.5, 0.5, 100.0);
  }
  if (auto props = n.find("props"))
    for (const auto& p : props->items()) s.props.push_back(parseProp(p));
  if (auto lights = n.find("lights"))
    for (const auto& l : lights->items()) s.lights.push_back(parseLight(l));
  return s;
}

RenderSettings parseRender(const JsonNode& n) {
  n.allowOnly({"resolution", "fps", "spp", "crf"});
  RenderSettings r;
  if (auto res = n.find("resolution")) {
    if (!res->isArray() || res->size() != 2) res->fail("expected [width, height]");
    r.width = static_cast<int>(res->at(0).asInt(16, 7680));
    r.height = static_cast<int>(res->at(1).asInt(16, 4320));
  }
  r.fps = n.get("fps", 30.0, 1.0, 120.0);
  r.spp = static_cast<int>(n.getInt("spp", 4, 1, 1024));
  r.crf = static_cast<int>(n.getInt("crf", 20, 0, 51));
  return r;
}

SpeechSettings parseSpeech(const JsonNode& n) {
  n.allowOnly({"turnGap"});
  SpeechSettings s;
  s.turnGap = n.get("turnGap", 0.4, 0.0, 10.0);
  return s;
}

Scene parse(std::shared_ptr<const JsonDocument> doc, std::filesystem::path file) {
  JsonNode root = doc->root();
  if (!root.isObject()) root.fail("expected a scene object");
  // `gestures` is read by the behave stage (behavior/gesture_dictionary.h), which owns its format.
  root.allowOnly({"$schema", "name", "description", "seed", "language", "agents", "world", "gestures", "stage", "render", "speech"});
  Scene s;
  s.file = std::move(file);
  s.document = doc;
  s.name = root["name"].asNonEmptyString();
  for (char c : s.name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      root["name"].fail("expected a name of letters, digits, '-' and '_' (it names render/<name>/)");
  s.seed = static_cast<uint64_t>(root.getInt("seed", 1, 0, INT64_MAX));
  // Whether the language is one the grammar speaks is the language stage's check
  // (language/languages.h), made by `check` and `say`; here only its form.
  s.language = root.get("language", std::string("en"));
  if (s.language.size() != 2 || !std::islower(static_cast<unsigned char>(s.language[0])) ||
      !std::islower(static_cast<unsigned char>(s.language[1])))
    root["language"].fail("expected a two-letter language code such as \"en\" or \"it\"");

  JsonNode agents = root["agents"];
  if (!agents.isArray() || agents.size() < kMinAgents || agents.size() > kMaxAgents)
    agents.fail("expected an array of two to four agents");
  std::vector<std::string> names;
  for (size_t i = 0; i < agents.size(); ++i) {
    JsonNode a = agents.at(i);
    s.agents.push_back(parseAgent(a));
    Agent& agent = s.agents.back();
    if (std::find(names.begin(), names.end(), agent.name) != names.end())
      a["name"].fail("duplicate agent name '" + agent.name + "'");
    names.push_back(agent.name);
    if (!a.has("position")) agent.position = arcPosition(i, agents.size());
  }
  if (auto st = root.find("stage")) s.stage = parseStage(*st);
  if (auto r = root.find("render")) s.render = parseRender(*r);
  // After the render settings: the shortest shot is at least one frame.
  if (auto st = root.find("stage"))
    if (auto c = st->find("camera")) s.stage.camera = parseCamera(*c, s.render.fps);
  if (auto sp = root.find("speech")) s.speech = parseSpeech(*sp);
  s.world = parseWorld(root["world"], names);  // last: it refers to the agents
  return s;
}

}  // namespace

const Agent* Scene::findAgent(const std::string& n) const {
  for (const auto& a : agents)
    if (a.name == n) return &a;
  return nullptr;
}

const Agent& Scene::agent(const std::string& n) const {
  if (const Agent* a = findAgent(n)) return *a;
  throw Error(file.string() + ": no agent named '" + n + "'");
}

const Agent& Scene::other(const std::string& n) const {
  const Agent& a = agent(n);
  if (agents.size() != 2)
    throw Error(file.string() + ": the agent other than '" + n + "' is ambiguous among " +
                std::to_string(agents.size()) + " agents");
  return &a == &agents[0] ? agents[1] : agents[0];
}

void Scene::fail(const std::string& pointer, const std::string& message) const {
  if (document) document->nodeAt(pointer).fail(message);
  throw InputError(name + ": " + pointer + ": " + message);
}

std::vector<const Agent*> Scene::others(const std::string& n) const {
  agent(n);  // throws when unknown
  std::vector<const Agent*> out;
  for (const auto& a : agents)
    if (a.name != n) out.push_back(&a);
  return out;
}

Vec3 Scene::facingPoint(const std::string& n) const {
  const std::vector<const Agent*> group = others(n);
  if (group.size() == 1) return group.front()->position;
  Vec3 centre{0, 0, 0};
  for (const Agent* a : group)
    for (int k = 0; k < 3; ++k) centre[k] += a->position[k] / static_cast<double>(group.size());
  return centre;
}

Vec3 arcPosition(size_t index, size_t count) {
  if (count < 2) return {0, 0, 0};
  const double step = std::numbers::pi / static_cast<double>(count - 1);  // the half circle's share
  const double radius = 0.6 / std::sin(step / 2);                          // neighbours 1.2 m apart
  auto onArc = [&](size_t i) {
    const double angle = std::numbers::pi - step * static_cast<double>(i);  // from -x over -z to +x
    return Vec3{radius * std::cos(angle), 0, -radius * std::sin(angle)};
  };
  double meanZ = 0;
  for (size_t i = 0; i < count; ++i) meanZ += onArc(i)[2] / static_cast<double>(count);
  Vec3 p = onArc(index);
  p[2] -= meanZ;
  // sin(pi) and cos(pi/2) are not exactly 0 in floating point: keep the floor's grid clean.
  for (double& v : p)
    if (std::abs(v) < 1e-9) v = 0;
  return p;
}

Scene loadScene(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(path.string() + ": no such scene file");
  return parse(JsonDocument::parseFile(path), path);
}

Scene loadSceneText(std::string text, std::string fileName) {
  return parse(JsonDocument::parseText(std::move(text), fileName), fileName);
}

}  // namespace animconv::scene
