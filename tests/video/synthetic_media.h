#pragma once
// Inputs made in the test: a 16-bit mono WAV of a voice-like signal and numbered PNG frames
// of a moving pattern, so the muxer can be tested before any stage upstream has run.
#include <filesystem>
#include <vector>

#include "video/mux.h"

namespace animconv::test {

// Three harmonics under a syllable-rate envelope with a rising pitch: correlates sharply at
// one lag only, and AAC keeps its waveform.
std::vector<float> voiceLikeSignal(int sampleRate, double seconds);

// A 16-bit PCM mono WAV, written by hand (RIFF header + samples).
void writeWav16(const std::filesystem::path& path, const std::vector<float>& samples, int sampleRate);

// frames/00000.png ... : a soft gradient with a square that moves by 3 pixels a frame.
void writeTestFrames(const std::filesystem::path& framesDir, int first, int count, int width, int height);

// A conversation of `seconds` in `dir`: its speech.wav and the clip's frames (160x90 at 30 fps),
// and the quiet mux of them into clip.mp4.
video::MuxRequest syntheticClip(const std::filesystem::path& dir, double seconds);

}  // namespace animconv::test
