#pragma once
// A record of every transition the nets make, for inspection (`animconv behave --trace`).
#include <filesystem>
#include <string>
#include <vector>

namespace animconv::patnet {

struct Transition {
  double time = 0;         // simulation clock, seconds
  int netId = -1;
  std::string net;         // the instance's name: "gest-net:check"
  std::string from, to;    // node names; "" before the first node, "(exit)" / "(killed)" at the end
  std::string why;         // the arc's condition, the probability drawn, who invoked or killed it
};

// One transition per line, tab-separated: time net from to why (time in seconds, 4 decimals).
std::string formatTrace(const std::vector<Transition>& trace);
void writeTrace(const std::filesystem::path& path, const std::vector<Transition>& trace);

}  // namespace animconv::patnet
