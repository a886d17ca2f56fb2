#include "figure/anthropometry.h"

#include <algorithm>
#include <cmath>

#include "core/json_document.h"

namespace animconv::figure {

std::vector<FigureParams> loadFigureParams(const std::filesystem::path& path) {
  const auto doc = JsonDocument::parseFile(path);
  return parseFigureParams(doc->root());
}

std::vector<FigureParams> parseFigureParams(const JsonNode& root) {
  root.allowOnly({"$comment", "figures"});
  const JsonNode figures = root["figures"];
  if (!figures.isObject()) figures.fail("expected an object of figures by model name");
  std::vector<FigureParams> out;
  for (const auto& [name, node] : figures.members()) {
    if (!node.isObject()) node.fail("expected an object");
    node.allowOnly({"description", "height", "girth", "belly", "shoulderWidth", "hipWidth", "headSize",
                    "limbThickness", "colors"});
    FigureParams p;
    p.name = name;
    p.description = node.get("description", std::string());
    p.height = node["height"].asNumber(1.2, 2.3);
    p.girth = node.get("girth", 1.0, 0.7, 1.5);
    p.belly = node.get("belly", 0.0, 0.0, 1.0);
    p.shoulderWidth = node.get("shoulderWidth", 0.245, 0.18, 0.32);
    p.hipWidth = node.get("hipWidth", 1.0, 0.7, 1.4);
    p.headSize = node.get("headSize", 1.0, 0.8, 1.25);
    p.limbThickness = node.get("limbThickness", 1.0, 0.7, 1.4);
    const JsonNode colors = node["colors"];
    if (!colors.isObject()) colors.fail("expected an object of material name -> [r, g, b]");
    for (const auto& [material, value] : colors.members()) {
      if (std::find(kFigureMaterials.begin(), kFigureMaterials.end(), material) == kFigureMaterials.end()) {
        std::string known;
        for (const auto& m : kFigureMaterials) known += (known.empty() ? "'" : ", '") + m + "'";
        value.fail("expected one of the figures' materials " + known + ", found '" + material + "'");
      }
      if (!value.isArray() || value.size() != 3) value.fail("expected [r, g, b] with components in 0..1");
      p.colors[material] = glm::vec3(float(value.at(0).asNumber(0, 1)), float(value.at(1).asNumber(0, 1)),
                                     float(value.at(2).asNumber(0, 1)));
    }
    out.push_back(std::move(p));
  }
  if (out.empty()) figures.fail("expected at least one figure");
  return out;
}

BodyLandmarks bodyLandmarks(const FigureParams& p) {
  BodyLandmarks b{};
  const float H = float(p.height);
  const float g = float(p.girth);
  b.height = H;
  b.girth = g;
  b.limb = g * float(p.limbThickness);
  // Heights (Drillis & Contini): ankle .039, knee .285, hip joint ~.50, shoulder .818, chin .870.
  b.ankleY = 0.045f * H;
  b.kneeY = 0.285f * H;
  b.hipY = 0.505f * H;
  b.crotchY = 0.472f * H;
  b.rootY = 0.545f * H;
  b.vl5Y = 0.600f * H;
  b.vt10Y = 0.690f * H;
  b.vt1Y = 0.812f * H;
  b.vc4Y = 0.848f * H;
  b.spineZ = -0.030f * H * g;
  // Torso breadths (chest .17 H at the armpits, hips .19 H) scaled by girth.
  b.chestHalfWidth = 0.085f * H * std::pow(g, 0.8f);
  b.chestHalfDepth = 0.058f * H * g;
  b.waistHalfWidth = 0.075f * H * g;
  b.hipHalfWidth = 0.090f * H * float(p.hipWidth) * std::pow(g, 0.7f);
  b.bellyDepth = 0.030f * H * float(p.belly);
  b.hipX = 0.050f * H * float(p.hipWidth) * std::pow(g, 0.5f);
  // Arms (upper arm .186 H, forearm .146 H, hand .108 H).
  b.upperArm = 0.186f * H;
  b.forearm = 0.146f * H;
  b.handLength = 0.108f * H;
  b.palmLength = 0.058f * H;
  b.palmWidth = 0.048f * H * std::pow(g, 0.3f);
  b.palmThickness = 0.016f * H * std::pow(g, 0.5f);
  b.upperArmRadius = 0.026f * H * b.limb;
  b.forearmRadius = 0.021f * H * b.limb;
  b.wristRadius = 0.014f * H * std::pow(b.limb, 0.5f);
  b.fingerRadius = 0.0046f * H * std::pow(b.limb, 0.3f);
  b.shoulderY = 0.805f * H;
  b.shoulderX = std::max({0.5f * float(p.shoulderWidth) * H - 0.014f * H,
                          b.chestHalfWidth + b.upperArmRadius + 0.004f * H,
                          b.hipHalfWidth + 0.5f * b.palmThickness + 0.004f * H});
  b.clavicleX = 0.014f * H;
  b.clavicleY = 0.812f * H;
  b.clavicleZ = 0.030f * H * g;
  // Legs.
  b.thighRadius = 0.047f * H * b.limb;
  b.kneeRadius = 0.029f * H * b.limb;
  b.calfRadius = 0.033f * H * b.limb;
  b.ankleRadius = 0.019f * H * std::pow(b.limb, 0.5f);
  b.footLength = 0.152f * H;
  b.heelBack = 0.040f * H;
  b.footHalfWidth = 0.028f * H * std::pow(g, 0.4f);
  b.neckRadius = 0.029f * H * std::pow(g, 0.8f);
  // Head: .130 H from chin to crown, breadth .089 H, depth .111 H (scaled by headSize).
  const float hs = float(p.headSize);
  b.headHeight = 0.130f * H * hs;
  b.headHalfWidth = 0.0445f * H * hs * std::pow(g, 0.3f);
  b.headHalfDepth = 0.0555f * H * hs;
  b.chinY = H - b.headHeight;
  b.headCentreY = H - 0.46f * b.headHeight;
  b.headCentreZ = 0.006f * H;
  b.skullbaseY = b.chinY + 0.17f * b.headHeight;
  b.eyeY = H - 0.455f * b.headHeight;
  b.eyeX = 0.0185f * H * hs;
  b.eyeRadius = 0.0068f * H * hs;
  b.eyeZ = b.headCentreZ + 0.83f * b.headHalfDepth;
  b.mouthY = b.chinY + 0.255f * b.headHeight;
  b.mouthZ = b.headCentreZ + 0.90f * b.headHalfDepth;
  b.mouthHalfWidth = 0.0145f * H * hs;
  return b;
}

}  // namespace animconv::figure
