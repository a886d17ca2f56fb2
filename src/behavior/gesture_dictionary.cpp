#include "behavior/gesture_dictionary.h"

#include <algorithm>
#include <sstream>

#include "behavior/gesture_spec.h"
#include "core/json_document.h"

namespace animconv::behavior {

const GesturePrototype* GestureDictionary::find(const std::string& conceptName) const {
  auto it = gestures.find(conceptName);
  return it == gestures.end() ? nullptr : &it->second;
}

// "forward-up": one or two words of kDirections joined by '-'.
static std::string parseDirection(const JsonNode& node) {
  const std::string text = node.asNonEmptyString();
  std::stringstream parts(text);
  std::string part;
  int n = 0;
  while (std::getline(parts, part, '-')) {
    ++n;
    if (std::find(kDirections.begin(), kDirections.end(), part) == kDirections.end() || n > 2)
      node.fail("expected one or two of forward, back, up, down, left, right, in, out joined by '-'");
  }
  if (n == 0) node.fail("expected a direction");
  return text;
}

HandPose parseHandPose(const JsonNode& node, const HandshapeNames& handshapes) {
  node.allowOnly({"height", "distance", "lateral", "fingers", "palm", "handshape"});
  HandPose p;
  if (auto v = node.find("height")) p.height = v->asEnum(kHeights);
  if (auto v = node.find("distance")) p.distance = v->asEnum(kDistances);
  if (auto v = node.find("lateral")) p.lateral = v->asEnum(kLaterals);
  if (auto v = node.find("fingers")) p.fingers = parseDirection(*v);
  if (auto v = node.find("palm")) p.palm = parseDirection(*v);
  if (auto v = node.find("handshape")) p.handshape = handshapes.empty() ? v->asNonEmptyString() : v->asEnum(handshapes);
  return p;
}

static GesturePrototype parsePrototype(const std::string& name, const JsonNode& node,
                                       const std::vector<std::string>& types, const HandshapeNames& handshapes) {
  node.allowOnly({"type", "hands", "meaning", "strokeDuration", "strokePeak", "preparation", "relaxation",
                  "trajectory"});
  GesturePrototype g;
  g.conceptName = name;
  g.type = node["type"].asEnum(types);
  g.hands = node["hands"].asEnum({"left", "right", "both"});
  g.meaning = node.get("meaning", std::string());
  g.strokeDuration = node.get("strokeDuration", 0.5, 0.02, 5.0);
  g.strokePeak = node.get("strokePeak", 0.5, 0.0, 1.0);
  if (auto v = node.find("preparation")) g.preparation = v->asNumber(0.02, 5.0);
  if (auto v = node.find("relaxation")) g.relaxation = v->asNumber(0.02, 5.0);
  const JsonNode keys = node["trajectory"];
  if (keys.size() == 0) keys.fail("expected at least one pose");
  double last = -1;
  for (const JsonNode& k : keys.items()) {
    k.allowOnly({"at", "left", "right"});
    StrokeKey key;
    key.at = k["at"].asNumber(0.0, 1.0);
    if (key.at <= last) k["at"].fail("expected 'at' to increase along the trajectory");
    last = key.at;
    if (auto v = k.find("left")) key.left = parseHandPose(*v, handshapes);
    if (auto v = k.find("right")) key.right = parseHandPose(*v, handshapes);
    const bool needsLeft = g.hands != "right", needsRight = g.hands != "left";
    if ((!needsLeft && key.left) || (!needsRight && key.right))
      k.fail("poses a hand the gesture does not use (hands: " + g.hands + ")");
    g.trajectory.push_back(std::move(key));
  }
  // The first and last poses place every hand the gesture uses: preparation and relaxation
  // need to know where each hand goes.
  for (const StrokeKey* key : {&g.trajectory.front(), &g.trajectory.back()}) {
    if ((g.hands != "right" && !key->left) || (g.hands != "left" && !key->right))
      keys.fail("expected the first and last poses to place every hand the gesture uses (hands: " + g.hands + ")");
  }
  return g;
}

GestureDictionary parseGestureDictionary(const JsonNode& root, const HandshapeNames& handshapes) {
  root.allowOnly({"$schema", "description", "timing", "gestures", "beat"});
  GestureDictionary d;
  if (auto timing = root.find("timing")) {
    timing->allowOnly({"strokeAnticipation", "maxHold"});
    d.strokeAnticipation = timing->get("strokeAnticipation", d.strokeAnticipation, 0.0, 0.1);
    d.maxHold = timing->get("maxHold", d.maxHold, 0.0, 10.0);
  }
  for (const auto& [name, node] : root["gestures"].members())
    d.gestures.emplace(name, parsePrototype(name, node, {"iconic", "metaphoric", "deictic"}, handshapes));
  d.beat = parsePrototype("beat", root["beat"], {"beat"}, handshapes);
  return d;
}

GestureDictionary loadGestureDictionary(const std::filesystem::path& path, const HandshapeNames& handshapes) {
  auto doc = JsonDocument::parseFile(path);
  return parseGestureDictionary(doc->root(), handshapes);
}

GestureDictionary withSceneGestures(GestureDictionary dictionary, const scene::Scene& scene,
                                    const HandshapeNames& handshapes) {
  if (!scene.document) return dictionary;
  const auto section = scene.document->root().find("gestures");
  if (!section) return dictionary;
  if (!section->isObject()) section->fail("expected an object of gestures by concept, as in models/gestures.json");
  for (const auto& [name, node] : section->members()) {
    const auto entry = scene.world.lexicon.find(name);
    if (entry == scene.world.lexicon.end())
      node.fail("no concept '" + name + "' in world.lexicon; a scene's gesture is for one of its world's concepts");
    GesturePrototype g = parsePrototype(name, node, {"iconic", "metaphoric", "deictic"}, handshapes);
    const std::string semanticClass = scene::toString(entry->second.semanticClass);
    const std::string calledFor = representationalType(semanticClass);
    if (g.type != calledFor)
      node["type"].fail("concept '" + name + "' is " + semanticClass + ", which calls for " +
                        (calledFor.empty() ? std::string("no representational gesture")
                                           : (calledFor == "iconic" ? "an " : "a ") + calledFor + " gesture") +
                        " (§4.2)");
    dictionary.gestures.insert_or_assign(name, std::move(g));
  }
  return dictionary;
}

}  // namespace animconv::behavior
