#include "scene/gaze_table.h"

#include <vector>

namespace animconv::scene {

GazeTable parseGazeTable(const JsonNode& node) {
  node.allowOnly({"description", "floorShare", "backChannelNod", "states"});
  GazeTable t;
  t.place = node.place();
  if (auto f = node.find("floorShare")) t.floorShare = f->asNumber(0.0, 1.0);
  if (auto b = node.find("backChannelNod")) t.backChannelNod = b->asNumber(0.0, 1.0);
  if (auto states = node.find("states")) {
    states->allowOnly(std::vector<std::string>(kGazeActivities.begin(), kGazeActivities.end()));
    for (size_t a = 0; a < kGazeActivities.size(); ++a) {
      auto row = states->find(kGazeActivities[a]);
      if (!row) continue;
      row->allowOnly(std::vector<std::string>(kDyadGazes.begin(), kDyadGazes.end()));
      std::array<double, 4> w{};
      double sum = 0;
      for (size_t g = 0; g < kDyadGazes.size(); ++g) sum += w[g] = (*row)[kDyadGazes[g]].asNumber(0, 1e6);
      if (sum <= 0) row->fail("expected at least one state with a positive probability");
      t.states[a] = w;
    }
  }
  return t;
}

}  // namespace animconv::scene
