#pragma once
// A small autocorrelation pitch tracker, so the speech tests measure the audio itself rather
// than trusting the targets handed to Festival.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace animconv::test {

struct PitchFrame {
  double time = 0;    // centre of the frame, seconds
  double f0 = 0;      // Hz; 0 when unvoiced
  double rms = 0;     // of the frame
};

struct Audio {
  std::vector<int16_t> samples;
  int sampleRate = 16000;
  double duration() const { return static_cast<double>(samples.size()) / sampleRate; }
};

Audio readWav(const std::filesystem::path& path);

// 10 ms hop, 40 ms window, 60..400 Hz; a frame is voiced when its normalized autocorrelation
// peak is above 0.6, it is not near silence and it crosses zero less than once in 8 samples.
std::vector<PitchFrame> trackPitch(const Audio& audio);

// Statistics over the voiced frames of a track.
double medianF0(const std::vector<PitchFrame>& frames);
// Voiced frames with begin <= time < end.
std::vector<PitchFrame> voicedBetween(const std::vector<PitchFrame>& track, double begin, double end);
// The peak of a word: the highest value of the 3-frame median of its voiced frames (one frame's
// octave error does not make a peak).
double peakF0(const std::vector<PitchFrame>& voiced);

// RMS of the samples between two times.
double rmsBetween(const Audio& audio, double begin, double end);

}  // namespace animconv::test
