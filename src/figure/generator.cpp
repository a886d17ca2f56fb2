#include "figure/generator.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "figure/head.h"
#include "figure/segments.h"
#include "figure/skeleton.h"

namespace animconv::figure {

FigureAsset buildFigure(const FigureParams& params) {
  FigureAsset asset;
  asset.params = params;
  asset.body = bodyLandmarks(params);
  asset.joints = buildSkeleton(asset.body);
  asset.segments = buildBodySegments(asset.body, asset.joints);
  for (Segment& s : buildHeadSegments(asset.body, asset.joints)) asset.segments.push_back(std::move(s));
  asset.targetNames = faceTargetNames();
  nlohmann::json jaw = nlohmann::json::object();
  for (const auto& [target, degrees] : jawOpeningDegrees()) jaw[target] = degrees;
  asset.jointExtras["temporomandibular"] = {{"jawOpeningDegrees", jaw}};
  return asset;
}

std::string generateFigureGlb(const FigureParams& params) { return writeFigureGlb(buildFigure(params)); }

std::vector<std::filesystem::path> writeFigureModels(const std::filesystem::path& figuresFile,
                                                     const std::filesystem::path& outDir, const std::string& only) {
  std::vector<std::filesystem::path> written;
  for (const FigureParams& p : loadFigureParams(figuresFile)) {
    if (!only.empty() && p.name != only) continue;
    const auto path = outDir / (p.name + ".glb");
    writeFileAtomic(path, generateFigureGlb(p));
    written.push_back(path);
  }
  if (!only.empty() && written.empty()) throw InputError(figuresFile.string() + ": no figure named '" + only + "'");
  return written;
}

}  // namespace animconv::figure
