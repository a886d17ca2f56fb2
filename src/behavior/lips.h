#pragma once
// Lip shapes from the phonemes in three passes with coarticulation (§4.9, after Pelachaud [29]):
//   1. characteristicShapes: each phoneme's own viseme, with its degree of deformability;
//   2. coarticulate: a deformable phoneme takes on the shapes of its less deformable
//      neighbours, within a temporal window (anticipation reaches further than carry-over)
//      and a spatial constraint (a consonant opens no wider than its articulation allows;
//      lip rounding spreads freely);
//   3. sampleAtFrameRate: interpolation and smoothing at the frame rate, keeping the lips
//      closed on m, b and p.
#include <array>
#include <string>
#include <vector>

#include "behavior/score.h"
#include "behavior/visemes.h"
#include "speech/timeline.h"

namespace animconv::behavior {

using VisemeWeights = std::array<double, 9>;  // indexed as kVisemes

struct LipTarget {
  std::string phoneme;
  double start = 0, end = 0;
  double time = 0;                       // where the shape is reached: the phoneme's centre
  VisemeWeights weights{};
  double deformability = 0;
  bool closure = false;                  // a bilabial: the lips must meet
};

// The agent's phonemes in time order, with "pau" filling the silences between them.
std::vector<speech::Phoneme> agentPhonemes(const speech::Timeline& t, const std::string& agent);

std::vector<LipTarget> characteristicShapes(const std::vector<speech::Phoneme>& phonemes,
                                            const VisemeTable& table);
void coarticulate(std::vector<LipTarget>& targets, const VisemeTable& table);
std::vector<LipKey> sampleAtFrameRate(const std::vector<LipTarget>& targets, double fps, double duration);

// The three passes for one agent over the whole timeline (rest while it listens).
std::vector<LipKey> lipShapes(const speech::Timeline& t, const std::string& agent,
                              const VisemeTable& table, double fps);

int visemeIndex(const std::string& viseme);

}  // namespace animconv::behavior
