#include "speech/wav_file.h"

#include <EST_Wave.h>

#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" {
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
}

#include "core/atomic_file.h"
#include "core/error.h"

namespace animconv::speech {

void writeWav(const std::filesystem::path& path, const std::vector<int16_t>& samples, int sampleRate) {
  EST_Wave wave(static_cast<int>(samples.size()), 1, sampleRate);
  for (size_t i = 0; i < samples.size(); ++i) wave.a_no_check(static_cast<int>(i), 0) = samples[i];
  // The Speech Tools format the RIFF bytes in memory; writeFileAtomic writes them, so that a
  // full disk is reported with its reason and leaves no file behind.
  char* bytes = nullptr;
  size_t size = 0;
  FILE* memory = open_memstream(&bytes, &size);
  if (!memory) throw Error("cannot write " + path.string() + ": out of memory");
  const bool saved = wave.save(memory, "riff") == write_ok;
  std::fclose(memory);
  const std::string riff(bytes ? bytes : "", bytes ? size : 0);
  std::free(bytes);
  if (!saved) throw Error("cannot write " + path.string() + ": the Speech Tools could not format the WAV");
  writeFileAtomic(path, riff);
}

std::vector<int16_t> resample(const std::vector<int16_t>& samples, int fromRate, int toRate) {
  if (fromRate == toRate || samples.empty()) return samples;
  AVChannelLayout mono = AV_CHANNEL_LAYOUT_MONO;
  SwrContext* swr = nullptr;
  if (swr_alloc_set_opts2(&swr, &mono, AV_SAMPLE_FMT_S16, toRate, &mono, AV_SAMPLE_FMT_S16, fromRate, 0,
                          nullptr) < 0 ||
      swr_init(swr) < 0) {
    swr_free(&swr);
    throw Error("libswresample cannot convert " + std::to_string(fromRate) + " Hz to " +
                std::to_string(toRate) + " Hz");
  }
  int capacity = swr_get_out_samples(swr, static_cast<int>(samples.size())) + 64;
  std::vector<int16_t> out(static_cast<size_t>(capacity));
  const uint8_t* in = reinterpret_cast<const uint8_t*>(samples.data());
  uint8_t* dst = reinterpret_cast<uint8_t*>(out.data());
  int n = swr_convert(swr, &dst, capacity, &in, static_cast<int>(samples.size()));
  int total = n < 0 ? 0 : n;
  // Drain what the filter still holds.
  while (n > 0 && total < capacity) {
    dst = reinterpret_cast<uint8_t*>(out.data() + total);
    n = swr_convert(swr, &dst, capacity - total, nullptr, 0);
    if (n > 0) total += n;
  }
  swr_free(&swr);
  out.resize(static_cast<size_t>(total));
  return out;
}

}  // namespace animconv::speech
