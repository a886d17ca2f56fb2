#pragma once
// models/voices.json: pitch statistics for the Festival voices that do not carry their own
// (int_lr_params), so that their range does not depend on which voice was loaded before, and
// the heights of a voice's boundary tones where its diphones need their own.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "speech/f0_contour.h"
#include "speech/festival_engine.h"

namespace animconv {
class JsonNode;
}

namespace animconv::speech {

struct VoiceSetting {
  std::optional<double> f0Mean, f0Std;
  BoundaryHeights boundaries;
};

// Located errors for a malformed file.
using VoiceSettings = std::map<std::string, VoiceSetting>;
VoiceSettings loadVoiceSettings(const std::filesystem::path& file);
VoiceSettings parseVoiceSettings(const JsonNode& root);
// The voice with the file's statistics in place of its own, when the file gives them.
VoiceInfo withSettings(VoiceInfo voice, const VoiceSettings& settings);
// The voice's boundary heights: the file's, or the contour's defaults.
BoundaryHeights boundaryHeights(const std::string& voice, const VoiceSettings& settings);

}  // namespace animconv::speech
