#pragma once
// The face's vocabulary, named once for every stage: the FACS action units (Ekman & Friesen;
// §4.6, §4.9) a facial action in score.json names, the visemes of its lip keys (Preston
// Blair's mouth shapes as Rhubarb Lip Sync names them, §4.9), and the figure's morph target
// for each. behave writes these names, the figure generator builds one target per name
// (figure/head.cpp) and animate sets the targets' weights (motion/face_motion.cpp). Header
// only: the figure and motion libraries read it without linking behave.
#include <string>
#include <vector>

namespace animconv::behavior {

// The action units the rules use and the figure has morph targets for.
inline constexpr const char* kInnerBrowRaiser = "AU1";
inline constexpr const char* kOuterBrowRaiser = "AU2";
inline constexpr const char* kBrowLowerer = "AU4";
inline constexpr const char* kLipCornerPuller = "AU12";
inline constexpr const char* kLipCornerDepressor = "AU15";
inline constexpr const char* kLipsPart = "AU25";
inline constexpr const char* kJawDrop = "AU26";
inline constexpr const char* kBlink = "AU45";
inline const std::vector<std::string> kActionUnits = {kInnerBrowRaiser,    kOuterBrowRaiser, kBrowLowerer,
                                                      kLipCornerPuller,    kLipCornerDepressor, kLipsPart,
                                                      kJawDrop,            kBlink};

// A closed (M B P), B slightly open with the teeth together (K S T EE), C open (EH AE), D wide
// open (AA), E slightly rounded (AO ER), F puckered (UW OW W), G teeth on lip (F V), H tongue
// up (L), X rest.
inline const std::vector<std::string> kVisemes = {"A", "B", "C", "D", "E", "F", "G", "H", "X"};
inline constexpr const char* kRestViseme = "X";

// The morph target of a viseme: "D" -> "viseme_D". An action unit's target is its own name.
inline std::string visemeTarget(const std::string& viseme) { return "viseme_" + viseme; }

// Every morph target of the face, in the figure's order: the action units, then the visemes.
inline std::vector<std::string> faceTargetNames() {
  std::vector<std::string> names = kActionUnits;
  for (const std::string& v : kVisemes) names.push_back(visemeTarget(v));
  return names;
}

}  // namespace animconv::behavior
