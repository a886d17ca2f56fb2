#include "speech/voice_settings.h"

#include "core/json_document.h"

namespace animconv::speech {

VoiceSettings loadVoiceSettings(const std::filesystem::path& file) {
  auto doc = JsonDocument::parseFile(file);
  return parseVoiceSettings(doc->root());
}

VoiceSettings parseVoiceSettings(const JsonNode& root) {
  if (!root.isObject()) root.fail("expected an object with 'voices'");
  root.allowOnly({"description", "voices"});
  VoiceSettings out;
  for (const auto& [name, v] : root["voices"].members()) {
    v.allowOnly({"f0Mean", "f0Std", "highBoundary", "lowBoundary", "continuationRise"});
    VoiceSetting s;
    if (v.has("f0Mean") != v.has("f0Std")) v.fail("expected both 'f0Mean' and 'f0Std', or neither");
    if (v.has("f0Mean")) {
      s.f0Mean = v["f0Mean"].asNumber(40, 500);
      s.f0Std = v["f0Std"].asNumber(1, 200);
    }
    s.boundaries.high = v.get("highBoundary", s.boundaries.high, 100.0, 250.0);
    s.boundaries.low = v.get("lowBoundary", s.boundaries.low, -50.0, 50.0);
    s.boundaries.continuation = v.get("continuationRise", s.boundaries.continuation, 0.0, 150.0);
    out[name] = s;
  }
  return out;
}

VoiceInfo withSettings(VoiceInfo voice, const VoiceSettings& settings) {
  auto it = settings.find(voice.name);
  if (it == settings.end() || !it->second.f0Mean) return voice;
  voice.f0Mean = *it->second.f0Mean;
  voice.f0Std = *it->second.f0Std;
  return voice;
}

BoundaryHeights boundaryHeights(const std::string& voice, const VoiceSettings& settings) {
  auto it = settings.find(voice);
  return it == settings.end() ? BoundaryHeights{} : it->second.boundaries;
}

}  // namespace animconv::speech
