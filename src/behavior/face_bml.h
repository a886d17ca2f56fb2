#pragma once
// The face, gaze and head parts of the BML blocks (bml.h): <faceLexeme> for brow raises and
// frowns, <faceFacs> for blinks and emblems, <gaze> for each gaze shift (held until the
// next), <head lexeme="NOD">. Sync points are seconds from the block's start; attributes BML
// lacks (the functional group, the gaze net's node, the 3D point) are in the animconv namespace.
#include <optional>

#include "behavior/bml.h"

namespace animconv::behavior {

// The agent's behaviours that start in [from, to) on the speech clock.
void appendFaceGazeHead(BmlBlock& block, const AgentScore& agent, const std::string& otherAgent, double from,
                        double to);
// The speaker's face, gaze and head from the turn's start to the next turn's (from 0 for the first).
void appendFaceGazeHead(BmlBlock& block, const Score& score, const speech::Timeline& t, const speech::Turn& turn);
// Each listener's block for the same span, "turn-NN-<listener>", for every agent but the
// speaker (the addressee and, in a group, the bystanders) that does anything there.
std::vector<BmlBlock> listenerBlocks(const Score& score, const speech::Timeline& t, const speech::Turn& turn);

}  // namespace animconv::behavior
