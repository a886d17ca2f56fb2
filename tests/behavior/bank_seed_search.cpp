// Finds the seeds with which the bank scene shows every behaviour of the paper's §2.1
// paragraph (the checks of bank_section21_test.cpp, tests/behavior/bank_fragment.h). The
// behaviours are probabilistic (§4.8), so only some seeds show them all; this runs the face
// and gaze rules alone on a speech.json made by `animconv speak`, thousands of seeds a minute.
//   bank-seed-search SCENE SPEECH_JSON FIRST LAST
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "bank_fragment.h"
#include "behavior/face_and_gaze.h"
#include "scene/scene.h"

using namespace animconv;
using namespace animconv::test::fragment;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s SCENE SPEECH_JSON FIRST_SEED LAST_SEED\n", argv[0]);
    return 2;
  }
  try {
    scene::Scene scene = scene::loadScene(argv[1]);
    const speech::Timeline t = speech::readTimeline(argv[2]);
    const long first = std::atol(argv[3]), last = std::atol(argv[4]);
    const Fragment f = findFragment(t, "Gilbert", "George");
    const char* names[] = {"affirmations", "mutual gaze", "question ends", "blinks", "accents"};
    long passed[5] = {0}, all = 0;
    for (long seed = first; seed <= last; ++seed) {
      scene.seed = static_cast<uint64_t>(seed);
      behavior::Score s;
      for (const auto& a : scene.agents) s.agents.push_back(behavior::AgentScore{a.name, {}, {}, {}, {}, {}});
      behavior::generateFaceAndGaze(scene, t, s, nullptr);
      const Failures checks[5] = {affirmationSignals(f, t, s), mutualGazeDuringQuestions(f, t, s), questionEnds(f, t, s),
                                  blinksAfterAffirmatives(f, t, s), accentSignals(f, t, s, 1.0)};
      bool ok = true;
      for (int i = 0; i < 5; ++i) {
        passed[i] += checks[i].empty();
        ok &= checks[i].empty();
      }
      if (ok) std::printf("seed %ld shows the whole fragment\n", seed);
      all += ok;
    }
    const double n = double(last - first + 1);
    for (int i = 0; i < 5; ++i) std::printf("%s: %ld of %.0f seeds (%.1f%%)\n", names[i], passed[i], n, 100 * passed[i] / n);
    std::printf("all: %ld of %.0f seeds\n", all, n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
