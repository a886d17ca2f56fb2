#pragma once
// Frames on disk: 8-bit sRGB PNG (core/png_file.h, a fast compression level) or half-float
// linear EXR through OpenImageIO (core/image_files.h), chosen by the extension, written atomically. The PNG carries which animation
// and which settings it shows, so an interrupted render can skip the frames it finished.
#include <filesystem>
#include <map>
#include <cstdint>
#include <string>
#include <vector>

#include "render/integrator.h"

namespace animconv::render {

using ImageMetadata = std::map<std::string, std::string>;  // "animconv:hash" -> "..."

void writeImage(const std::filesystem::path& path, const Image& image, const ImageMetadata& metadata);

// The image as 8-bit sRGB, three bytes a pixel, as a PNG frame holds it.
std::vector<uint8_t> toSrgb8(const Image& image);

// An 8-bit sRGB PNG of those pixels (toSrgb8), written atomically.
void writePng(const std::filesystem::path& path, int width, int height, const std::vector<uint8_t>& rgb,
              const ImageMetadata& metadata);

// The string attributes of an image file; empty when the file is missing or unreadable. A
// PNG's are its text chunks (core/png_file.h), other files' are read through OpenImageIO.
ImageMetadata readImageMetadata(const std::filesystem::path& path);

}  // namespace animconv::render
