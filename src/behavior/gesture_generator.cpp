#include "behavior/gesture_generator.h"

#include <algorithm>
#include <deque>
#include <tuple>

#include <fmt/format.h>

#include "behavior/gesture_board.h"
#include "behavior/gesture_pointing.h"
#include "behavior/parse_net.h"
#include "core/error.h"
#include "patnet/scheduler.h"

namespace animconv::behavior {

// Numbers the gestures in order of start and rewrites the beats' superimposedOn to match.
static void numberGestures(std::map<std::string, std::vector<Gesture>>& byAgent,
                           const std::vector<std::string>& agentOrder) {
  std::vector<std::tuple<double, size_t, size_t, Gesture*>> all;
  for (size_t a = 0; a < agentOrder.size(); ++a) {
    auto& list = byAgent[agentOrder[a]];
    for (size_t i = 0; i < list.size(); ++i) all.emplace_back(list[i].phases.start, a, i, &list[i]);
  }
  std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) {
    return std::tie(std::get<0>(x), std::get<1>(x), std::get<2>(x)) < std::tie(std::get<0>(y), std::get<1>(y), std::get<2>(y));
  });
  std::map<std::string, std::string> renamed;
  for (size_t n = 0; n < all.size(); ++n) {
    Gesture* g = std::get<3>(all[n]);
    const std::string id = fmt::format("g-{:02}", n);
    renamed[g->id] = id;
    g->id = id;
  }
  for (auto& [agent, list] : byAgent) {
    for (auto& g : list)
      if (g.superimposedOn) g.superimposedOn = renamed.at(*g.superimposedOn);
    std::stable_sort(list.begin(), list.end(),
                     [](const Gesture& a, const Gesture& b) { return a.phases.start < b.phases.start; });
  }
}

GestureResult generateGestures(const scene::Scene& scene, const speech::Timeline& timeline,
                               const GestureDictionary& dictionary, const GestureLimits& limits) {
  for (const auto& turn : timeline.turns)
    if (!scene.findAgent(turn.speaker))
      throw InputError(fmt::format("speech.json: turn {} is spoken by '{}', who is not in scene '{}'", turn.index,
                                   turn.speaker, scene.name));
  patnet::Scheduler scheduler(Rng(scene.seed, "behavior/gesture"), 0.01,
                              timeline.turns.empty() ? 0.0 : std::min(0.0, timeline.turns.front().start));
  std::deque<GestureBoard> boards;
  std::vector<std::string> order;
  for (const auto& agent : scene.agents) {
    GestureBoard& b = boards.emplace_back();
    b.agent = agent.name;
    b.gestureSpace = agent.gestureSpace;
    b.dictionary = &dictionary;
    b.limits = &limits;
    b.hands = restHands(limits);
    b.pointing = pointingGestures(scene, agent.name);
    order.push_back(agent.name);
    scheduler.invoke<ParseNet>(b, timeline, agent.personality.get("gestureRate"));
  }
  scheduler.run();
  GestureResult result;
  for (const auto& b : boards) result.gestures[b.agent].assign(b.gestures.begin(), b.gestures.end());
  numberGestures(result.gestures, order);
  result.trace = scheduler.trace();
  return result;
}

}  // namespace animconv::behavior
