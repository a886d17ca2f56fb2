#pragma once
// The speak stage (§4.1): utterances.json -> speech.wav, turn-NN.wav and speech.json, the
// one clock every later stage synchronizes to.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "language/utterances.h"
#include "scene/scene.h"
#include "speech/timeline.h"

namespace animconv::speech {

// Speaks every turn with its speaker's voice and personality, writes the WAVs and
// speech.json into outDir (each atomically, and only once every turn was spoken), and
// returns the timeline. Bad input (an unknown voice, an empty or unsayable turn) is an
// InputError naming it; nothing is written then.
Timeline synthesize(const scene::Scene& scene, const language::Utterances& utterances,
                    const std::filesystem::path& outDir);

// Every agent's voice is one Festival has installed and speaks the scene's language; otherwise
// an error at the agent's "voice" naming the installed voices (for `animconv check`;
// synthesize checks the same).
void checkVoices(const scene::Scene& scene);

// The phones each Festival phone set the scene's voices speak can produce ("radio" -> aa, ae,
// ..., pau), for checking the lips' tables before a run.
std::map<std::string, std::vector<std::string>> phoneSetsOf(const scene::Scene& scene);

// The timeline's sample rate: both diphone voices speak at 16 kHz; any other voice is
// resampled to it.
constexpr int kSpeechSampleRate = 16000;

}  // namespace animconv::speech
