#pragma once
// A figure's anthropometric parameters (models/figures.json) and the body landmarks derived
// from them. Segment proportions are fractions of stature after Drillis and Contini's
// table, as Jack's anthropometric figures were scaled from stature (Badler et al. 1993).
#include "core/json_document.h"
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace animconv::figure {

// The materials the generator makes a figure's parts of (segments.cpp, head.cpp), which a
// figure's colors name.
inline const std::vector<std::string> kFigureMaterials = {"skin",      "hair", "brows", "shirt", "trousers", "shoes",
                                                          "eye-white", "iris", "pupil", "lips",  "teeth",    "mouth"};

struct FigureParams {
  std::string name;              // the model name: "jack-tall"
  std::string description;
  double height = 1.75;          // stature, metres
  double girth = 1.0;            // torso and limb thickness relative to an average build
  double belly = 0.0;            // extra abdominal depth, 0..1
  double shoulderWidth = 0.245;  // biacromial breadth as a fraction of stature
  double hipWidth = 1.0;         // hip breadth relative to an average build
  double headSize = 1.0;         // head dimensions relative to an average head for the stature
  double limbThickness = 1.0;    // arm and leg radii relative to girth
  std::map<std::string, glm::vec3> colors;  // material name -> linear RGB baseColorFactor
};

// Every figure in a figures file, in name order; located errors for a malformed file.
std::vector<FigureParams> loadFigureParams(const std::filesystem::path& path);
std::vector<FigureParams> parseFigureParams(const JsonNode& root);

// Where the joints and surfaces of a figure are, in metres, in the rest pose
// (standing, arms down, facing +Z, y up, feet on y = 0; the figure's left is +X).
struct BodyLandmarks {
  float height, girth, limb;
  float ankleY, kneeY, hipY, hipX, crotchY, rootY;
  float vl5Y, vt10Y, vt1Y, vc4Y, skullbaseY, spineZ;
  float chestHalfWidth, chestHalfDepth, hipHalfWidth, waistHalfWidth, bellyDepth;
  float shoulderX, shoulderY, clavicleX, clavicleY, clavicleZ;
  float upperArm, forearm, handLength, palmLength, palmWidth, palmThickness;
  float upperArmRadius, forearmRadius, wristRadius, fingerRadius;
  float thighRadius, kneeRadius, calfRadius, ankleRadius, footLength, heelBack, footHalfWidth;
  float neckRadius;
  float headHeight, headHalfWidth, headHalfDepth, headCentreY, headCentreZ, chinY;
  float eyeY, eyeX, eyeZ, eyeRadius;
  float mouthY, mouthZ, mouthHalfWidth;
};

BodyLandmarks bodyLandmarks(const FigureParams& params);

}  // namespace animconv::figure
