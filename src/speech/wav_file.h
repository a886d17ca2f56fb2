#pragma once
// The speech audio on disk: mono 16-bit PCM RIFF WAV, written atomically (core/atomic_file.h)
// through the Edinburgh Speech Tools' wave writer; rate changes through libswresample.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace animconv::speech {

void writeWav(const std::filesystem::path& path, const std::vector<int16_t>& samples, int sampleRate);

// Mono 16-bit samples from `fromRate` to `toRate` (libswresample; the same input gives the
// same output).
std::vector<int16_t> resample(const std::vector<int16_t>& samples, int fromRate, int toRate);

}  // namespace animconv::speech
