#pragma once
// The speech track as the AAC encoder wants it: speech.wav (Festival's 16 kHz mono, or any
// WAV libavformat reads) decoded and resampled with libswresample to one channel of float
// samples at the output rate.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace animconv::video {

struct SpeechAudio {
  int sampleRate = 48000;
  std::vector<float> samples;  // mono, -1..1; sample n is the instant n / sampleRate

  double duration() const { return static_cast<double>(samples.size()) / sampleRate; }
};

// Throws InputError when the file is missing or is not audio.
SpeechAudio loadSpeechAudio(const std::filesystem::path& wav, int sampleRate = 48000);

// `count` samples from sample `first` on, silence where the recording does not reach.
std::vector<float> audioSpan(const SpeechAudio& audio, int64_t first, int64_t count);

}  // namespace animconv::video
