#pragma once
// The gesture dictionary (§4.2): the concept a word realizes -> a motion prototype that can
// represent it, read from models/gestures.json (format in docs/gesture.md). "This solution
// is provisional" in the paper too: forms are looked up, not generated from the semantics.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "behavior/score.h"
#include "scene/scene.h"

namespace animconv {
class JsonNode;
}

namespace animconv::behavior {

struct GesturePrototype {
  std::string conceptName;               // "check"; "beat" for the beat
  std::string type;                      // iconic, metaphoric, deictic, beat
  std::string hands;                     // left, right, both
  std::string meaning;
  double strokeDuration = 0.5;           // seconds of the full stroke
  double strokePeak = 0.5;               // 0..1: where the stroke's peak lies in it
  std::optional<double> preparation;     // seconds of a full preparation, if not the figure's
  std::optional<double> relaxation;
  std::vector<StrokeKey> trajectory;     // at least one key; `at` increasing 0..1
};

struct GestureDictionary {
  std::map<std::string, GesturePrototype> gestures;
  GesturePrototype beat;
  double strokeAnticipation = 0.04;      // the peak falls this long before the accented vowel
  double maxHold = 1.5;                  // longest post-stroke hold before the next gesture of an utterance

  const GesturePrototype* find(const std::string& conceptName) const;
};

// `handshapes`: the names a pose's handshape may take (score.h); when empty, any non-empty name.
GestureDictionary loadGestureDictionary(const std::filesystem::path& path, const HandshapeNames& handshapes = {});
GestureDictionary parseGestureDictionary(const JsonNode& root, const HandshapeNames& handshapes = {});

// The dictionary with the scene's own `gestures` section merged over it: an object of
// prototypes by concept in the format of models/gestures.json's `gestures`, so that a new
// world brings the iconic and metaphoric gestures of its concepts. A scene's prototype
// replaces the dictionary's for the same concept. Each names a concept of the scene's
// world.lexicon, of the type its semantic class calls for (§4.2); errors are located in the
// scene file.
GestureDictionary withSceneGestures(GestureDictionary dictionary, const scene::Scene& scene,
                                    const HandshapeNames& handshapes = {});

// A hand pose in the gesture-space vocabulary of score.h; unknown words are located errors.
HandPose parseHandPose(const JsonNode& node, const HandshapeNames& handshapes = {});

}  // namespace animconv::behavior
