#include "fuzz_targets.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "behavior/dyad.h"
#include "behavior/gesture_dictionary.h"
#include "behavior/gesture_limits.h"
#include "behavior/score.h"
#include "behavior/visemes.h"
#include "core/error.h"
#include "core/json_document.h"
#include "dialogue/dialogue.h"
#include "figure/anthropometry.h"
#include "figure/figure_model.h"
#include "language/utterances.h"
#include "motion/handshapes.h"
#include "render/animation_clip.h"
#include "scene/motion_limits.h"
#include "scene/scene.h"
#include "speech/timeline.h"
#include "speech/voice_settings.h"

namespace animconv::fuzz {

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// Runs `read`: it may accept the input or reject it with a located input error (exit 2 and
// file:line:column or the glTF index in the message); anything else is a finding.
template <typename Read>
void acceptOrReject(Read&& read) {
  try {
    read();
  } catch (const Error& e) {
    if (!e.isInputError()) finding(std::string("an error that is not bad input (exit 1): ") + e.what());
    // Every target's input is named "fuzz/...": a located error starts with it, as does a glTF
    // reader's (which gives the accessor or node index instead of a line).
    if (std::string(e.what()).rfind("fuzz/", 0) != 0) finding(std::string("an error that names no file: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("an exception that is not animconv's located error (") + typeid(e).name() + "): " + e.what());
  }
}

std::string text(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

// A JSON file's reader given the parsed document's root.
template <typename Parse>
void json(const uint8_t* data, size_t size, const char* fileName, Parse&& parse) {
  acceptOrReject([&] {
    const auto doc = JsonDocument::parseText(text(data, size), fileName);
    parse(doc->root());
  });
}

void sceneFile(const uint8_t* data, size_t size) {
  acceptOrReject([&] { scene::loadSceneText(text(data, size), "fuzz/scene.json"); });
}

void dialogueFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/dialogue.json", [](const JsonNode& root) { dialogue::parseDialogue(root); });
}

void utterancesFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/utterances.json", [](const JsonNode& root) { language::parseUtterances(root); });
}

void speechFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/speech.json", [](const JsonNode& root) { speech::parseTimeline(root); });
}

void scoreFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/score.json", [](const JsonNode& root) { behavior::parseScore(root); });
}

void animationGlb(const uint8_t* data, size_t size) {
  acceptOrReject([&] { render::AnimationClip::fromBytes(text(data, size), "fuzz/animation.glb"); });
}

void figureGlb(const uint8_t* data, size_t size) {
  acceptOrReject([&] { figure::parseFigureModel(text(data, size), "fuzz/figure.glb"); });
}

void gesturesFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/gestures.json", [](const JsonNode& root) { behavior::parseGestureDictionary(root); });
}

void handshapesFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/handshapes.json", [](const JsonNode& root) { motion::HandshapeLibrary::parse(root); });
}

void motionLimitsFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/motion-limits.json", [](const JsonNode& root) {
    scene::parseMotionLimits(root);
    behavior::parseGestureLimits(root);
  });
}

void visemesFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/visemes.json", [](const JsonNode& root) { behavior::VisemeTable::parse(root); });
}

void gazeDefaultsFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/gaze-defaults.json", [](const JsonNode& root) { behavior::parseGazeDefaults(root); });
}

void figuresFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/figures.json", [](const JsonNode& root) { figure::parseFigureParams(root); });
}

void voicesFile(const uint8_t* data, size_t size) {
  json(data, size, "fuzz/voices.json", [](const JsonNode& root) { speech::parseVoiceSettings(root); });
}

}  // namespace

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"scene", sceneFile},
      {"dialogue", dialogueFile},
      {"utterances", utterancesFile},
      {"speech", speechFile},
      {"score", scoreFile},
      {"animation-glb", animationGlb},
      {"figure-glb", figureGlb},
      {"gestures", gesturesFile},
      {"handshapes", handshapesFile},
      {"motion-limits", motionLimitsFile},
      {"visemes", visemesFile},
      {"gaze-defaults", gazeDefaultsFile},
      {"figures", figuresFile},
      {"voices", voicesFile},
  };
  return all;
}

const Target* findTarget(const std::string& name) {
  for (const Target& t : targets())
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace animconv::fuzz
