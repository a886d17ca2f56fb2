#pragma once
// The score as BML 1.0 (http://www.bml-initiative.org/bml/bml-1.0), the standard today's
// realizers read: one <bml> block per turn, characterId the speaker, its <speech> with
// <sync> marks at the word boundaries, and each behaviour with its sync points (start,
// ready, strokeStart, stroke, strokeEnd, relax, end) as seconds from the block's start,
// which is the turn's start on the speech clock. Each behaviour kind has its own writer.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "behavior/score.h"
#include "speech/timeline.h"

namespace animconv::behavior {

inline constexpr const char* kBmlNamespace = "http://www.bml-initiative.org/bml/bml-1.0";
inline constexpr const char* kAnimconvNamespace = "urn:animconv:score";  // for attributes BML lacks

struct BmlBlock {
  int turn = 0;
  std::string id;                        // "turn-00"
  std::string characterId;               // the speaker
  std::string language = "en";           // xml:lang: what the speech is in (speech.json)
  double origin = 0;                     // the block's start on the speech clock
  std::vector<std::string> elements;     // one XML element per behaviour, in order
};

std::string xmlEscape(std::string_view text);
std::string bmlTime(double secondsFromBlockStart);  // "0.812"

void appendSpeech(BmlBlock& block, const speech::Turn& turn);
// The speaker's gestures whose words are in this turn; aborted ones are left out.
void appendGestures(BmlBlock& block, const AgentScore& speaker);

std::vector<BmlBlock> bmlBlocks(const Score& score, const speech::Timeline& timeline);
std::string formatBml(const BmlBlock& block);
// Writes <dir>/turn-NN.xml for every turn, each file atomically; removes older turn files.
void writeBml(const std::filesystem::path& dir, const Score& score, const speech::Timeline& timeline);

}  // namespace animconv::behavior
