#include "pitch_tracker.h"

#include <EST_Wave.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace animconv::test {

Audio readWav(const std::filesystem::path& path) {
  EST_Wave w;
  if (w.load(EST_String(path.c_str())) != read_ok) throw std::runtime_error("cannot read " + path.string());
  Audio a;
  a.sampleRate = w.sample_rate();
  a.samples.resize(static_cast<size_t>(w.num_samples()));
  for (int i = 0; i < w.num_samples(); ++i) a.samples[static_cast<size_t>(i)] = w.a_no_check(i, 0);
  return a;
}

std::vector<PitchFrame> trackPitch(const Audio& audio) {
  const int rate = audio.sampleRate;
  const int hop = rate / 100, window = rate * 40 / 1000;
  const int minLag = rate / 400, maxLag = rate / 60;
  const auto& x = audio.samples;
  std::vector<PitchFrame> out;
  for (int c = window / 2; c + window / 2 + maxLag < static_cast<int>(x.size()); c += hop) {
    PitchFrame f;
    f.time = static_cast<double>(c) / rate;
    int b = c - window / 2;
    double energy = 0;
    for (int n = 0; n < window; ++n) energy += double(x[size_t(b + n)]) * x[size_t(b + n)];
    f.rms = std::sqrt(energy / window);
    int crossings = 0;  // noise (fricatives, bursts) crosses zero often; voicing rarely
    for (int n = 1; n < window; ++n) crossings += (x[size_t(b + n)] >= 0) != (x[size_t(b + n - 1)] >= 0);
    if (f.rms > 150 && crossings < window / 8) {
      std::vector<double> r(size_t(maxLag + 2), 0.0);
      for (int lag = minLag; lag <= maxLag + 1; ++lag) {
        double xy = 0, yy = 0;
        for (int n = 0; n < window; ++n) {
          double a = x[size_t(b + n)], y = x[size_t(b + n + lag)];
          xy += a * y;
          yy += y * y;
        }
        r[size_t(lag)] = xy / std::sqrt(energy * yy + 1e-9);
      }
      int bestLag = minLag;
      for (int lag = minLag; lag <= maxLag; ++lag)
        if (r[size_t(lag)] > r[size_t(bestLag)]) bestLag = lag;
      double best = r[size_t(bestLag)];
      if (best > 0.6) {
        // The best lag may be a multiple of the period (a subharmonic): take a submultiple
        // whose peak is nearly as good.
        int lag = bestLag;
        for (int k = 4; k >= 2; --k) {
          int l = static_cast<int>(std::lround(static_cast<double>(bestLag) / k));
          if (l <= minLag) continue;
          int peak = l;  // the local peak near bestLag / k
          for (int d = -2; d <= 2; ++d)
            if (l + d > minLag && l + d < maxLag && r[size_t(l + d)] > r[size_t(peak)]) peak = l + d;
          if (r[size_t(peak)] >= 0.95 * best) {
            lag = peak;
            break;
          }
        }
        double a = r[size_t(lag - 1)], m = r[size_t(lag)], z = r[size_t(lag + 1)];
        double denom = a - 2 * m + z;
        double shift = std::abs(denom) > 1e-12 ? 0.5 * (a - z) / denom : 0;
        f.f0 = rate / (lag + shift);
      }
    }
    out.push_back(f);
  }
  return out;
}

double medianF0(const std::vector<PitchFrame>& frames) {
  std::vector<double> v;
  for (const auto& f : frames)
    if (f.f0 > 0) v.push_back(f.f0);
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::vector<PitchFrame> voicedBetween(const std::vector<PitchFrame>& track, double begin, double end) {
  std::vector<PitchFrame> out;
  for (const auto& f : track)
    if (f.f0 > 0 && f.time >= begin && f.time < end) out.push_back(f);
  return out;
}

double peakF0(const std::vector<PitchFrame>& voiced) {
  if (voiced.size() < 3) return voiced.empty() ? 0 : medianF0(voiced);
  double peak = 0;
  for (size_t i = 1; i + 1 < voiced.size(); ++i) {
    double a = voiced[i - 1].f0, b = voiced[i].f0, c = voiced[i + 1].f0;
    peak = std::max(peak, std::max(std::min(a, b), std::min(std::max(a, b), c)));
  }
  return peak;
}

double rmsBetween(const Audio& audio, double begin, double end) {
  size_t b = size_t(std::max(0.0, begin) * audio.sampleRate);
  size_t e = std::min(audio.samples.size(), size_t(std::max(0.0, end) * audio.sampleRate));
  if (e <= b) return 0;
  double s = 0;
  for (size_t i = b; i < e; ++i) s += double(audio.samples[i]) * audio.samples[i];
  return std::sqrt(s / double(e - b));
}

}  // namespace animconv::test
