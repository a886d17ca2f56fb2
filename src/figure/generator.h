#pragma once
// The figure generator: anthropometric parameters -> joints, segments, face -> .glb bytes.
#include <filesystem>
#include <string>
#include <vector>

#include "figure/anthropometry.h"
#include "figure/gltf_writer.h"

namespace animconv::figure {

FigureAsset buildFigure(const FigureParams& params);
std::string generateFigureGlb(const FigureParams& params);

// Writes <outDir>/<model>.glb for every figure in the figures file (or only `only`);
// returns the paths written.
std::vector<std::filesystem::path> writeFigureModels(const std::filesystem::path& figuresFile,
                                                     const std::filesystem::path& outDir,
                                                     const std::string& only = "");

}  // namespace animconv::figure
